// One panel's renderer, run on its own thread so the window stays responsive. The UI submits requests (the
// newest replaces any waiting one, and a progressive render under way stops at its next chunk) and polls
// for results. Fast loops render in one go; the naive ones can render progressively: a few rows at a time
// (ProgressiveRows, from the renderer registry), the frame so far published a few times a second with the fraction done.
// The panels' jobs share one CPU gate: a render (or a progressive chunk) holds it, so the two panels take
// turns with all the cores instead of splitting them: each render then takes its own 2-core time.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "renderers/registry.h"

namespace rastray::viewer {

struct RenderRequest {
  std::shared_ptr<const Scene> scene;
  std::string renderer;
  RenderOptions options;
  bool progressive = false;  // row by row (the naive loops; others ignore it)
  uint64_t generation = 0;  // increases with every request; results carry it back
};

struct RenderResult {
  uint64_t generation = 0;
  std::string renderer;
  std::shared_ptr<const Scene> scene;  // what was rendered (its camera included), for the probe
  RenderOptions options;
  std::shared_ptr<const FrameBuffer> frame;  // the frame so far (complete when `complete`)
  double fraction = 0;  // of the outer loop done, for the progress bar
  bool progressive = false;
  bool complete = false;
  double time_s = 0;  // the renderer's own time so far
  std::vector<std::string> notes;
  std::string error;  // the render failed: this says why
};

class RenderJob {
 public:
  explicit RenderJob(std::shared_ptr<std::mutex> cpu_gate);
  ~RenderJob();  // stops the thread (a render under way finishes its current chunk or frame first)
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  void submit(RenderRequest request);
  // The newest result not yet taken, if any.
  std::optional<RenderResult> take();
  // Is a request waiting or being rendered?
  bool busy() const;

 private:
  void run();
  void render(const RenderRequest& request);
  void render_progressive(const RenderRequest& request, const RendererEntry& entry);
  bool superseded(uint64_t generation) const;  // a newer request came in (or the job is stopping)
  void publish(RenderResult result);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<RenderRequest> pending_;
  std::optional<RenderResult> result_;
  uint64_t newest_ = 0;
  bool working_ = false;
  bool stopping_ = false;
  std::shared_ptr<std::mutex> cpu_gate_;  // shared with the other panel's job
  std::thread thread_;
};

}  // namespace rastray::viewer
