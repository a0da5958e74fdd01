#include "viewer/render_job.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "renderers/registry.h"
#include "renderers/renderers.h"

namespace rastray::viewer {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
constexpr double kPublishInterval_s = 0.12;  // how often a progressive render shows its frame so far
}  // namespace

RenderJob::RenderJob(std::shared_ptr<std::mutex> cpu_gate)
    : cpu_gate_(std::move(cpu_gate)), thread_([this] { run(); }) {}

RenderJob::~RenderJob() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void RenderJob::submit(RenderRequest request) {
  {
    std::lock_guard lock(mutex_);
    newest_ = request.generation;
    pending_ = std::move(request);
  }
  wake_.notify_all();
}

std::optional<RenderResult> RenderJob::take() {
  std::lock_guard lock(mutex_);
  std::optional<RenderResult> r = std::move(result_);
  result_.reset();
  return r;
}

bool RenderJob::busy() const {
  std::lock_guard lock(mutex_);
  return working_ || pending_.has_value();
}

bool RenderJob::superseded(uint64_t generation) const {
  std::lock_guard lock(mutex_);
  return stopping_ || newest_ != generation;
}

void RenderJob::publish(RenderResult result) {
  std::lock_guard lock(mutex_);
  if (result.generation == newest_) result_ = std::move(result);
}

void RenderJob::run() {
  for (;;) {
    RenderRequest request;
    {
      std::unique_lock lock(mutex_);
      working_ = false;
      wake_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      request = std::move(*pending_);
      pending_.reset();
      working_ = true;
    }
    const RendererEntry* entry = find_renderer(request.renderer);
    if (request.progressive && entry && entry->make_rows)
      render_progressive(request, *entry);
    else
      render(request);
  }
}

void RenderJob::render(const RenderRequest& request) {
  RenderResult result;
  result.generation = request.generation;
  result.renderer = request.renderer;
  result.scene = request.scene;
  result.options = request.options;
  try {
    std::unique_lock gate(*cpu_gate_);
    if (superseded(request.generation)) return;  // a newer request came in while the other panel rendered
    RenderRun run = render_with(request.renderer, *request.scene, request.options);
    gate.unlock();
    result.frame = std::make_shared<FrameBuffer>(std::move(run.frame));
    result.time_s = run.time_s;
    result.notes = std::move(run.notes);
    result.fraction = 1;
    result.complete = true;
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  publish(std::move(result));
}

void RenderJob::render_progressive(const RenderRequest& request, const RendererEntry& entry) {
  RenderResult result;
  result.generation = request.generation;
  result.renderer = request.renderer;
  result.scene = request.scene;
  result.options = request.options;
  result.progressive = true;
  try {
    Clock::time_point start = Clock::now();
    std::unique_ptr<ProgressiveRows> rows = entry.make_rows(*request.scene, request.options);
    ProgressiveRows& bands = *rows;
    const int height = request.scene->camera.height;
    Clock::time_point last_publish = start;
    for (int y = 0; y < height;) {
      int y1 = std::min(height, y + bands.rows_per_chunk());
      {
        std::lock_guard gate(*cpu_gate_);
        bands.render_rows(y, y1);
      }
      y = y1;
      if (superseded(request.generation)) return;
      if (y == height) bands.finish();
      if (seconds_since(last_publish) >= kPublishInterval_s || y == height) {
        result.fraction = double(y) / height;
        result.complete = y == height;
        result.time_s = seconds_since(start);
        result.frame = std::make_shared<FrameBuffer>(bands.frame());
        publish(result);
        last_publish = Clock::now();
      }
    }
  } catch (const std::exception& e) {
    result.error = e.what();
    publish(std::move(result));
  }
}

}  // namespace rastray::viewer
