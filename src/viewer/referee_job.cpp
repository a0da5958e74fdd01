#include "viewer/referee_job.h"

#include <chrono>

namespace rastray::viewer {

RefereeJob::~RefereeJob() {
  if (running_.valid()) running_.wait();
}

void RefereeJob::request(RefereeInputs inputs) {
  if (!inputs.scene || !inputs.left || !inputs.right) return;
  if (result_for(inputs.left.get(), inputs.right.get())) return;
  if (running() && running_left_ == inputs.left && running_right_ == inputs.right) return;
  if (running()) {
    waiting_ = std::move(inputs);
    return;
  }
  waiting_.reset();
  start(std::move(inputs));
}

void RefereeJob::start(RefereeInputs inputs) {
  running_left_ = inputs.left;
  running_right_ = inputs.right;
  running_ = std::async(std::launch::async, [in = std::move(inputs)] {
    auto t0 = std::chrono::steady_clock::now();
    RefereeResult r;
    r.report = classify_mismatches(*in.scene, *in.left, *in.right, in.sides, in.threads);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.left = in.left;
    r.right = in.right;
    return r;
  });
}

bool RefereeJob::poll() {
  bool arrived = false;
  if (running() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    done_ = running_.get();  // leaves running_ invalid
    running_left_.reset();
    running_right_.reset();
    arrived = true;
  }
  if (!running() && waiting_) {
    RefereeInputs next = std::move(*waiting_);
    waiting_.reset();
    if (!result_for(next.left.get(), next.right.get())) start(std::move(next));
  }
  return arrived;
}

const RefereeResult* RefereeJob::result_for(const FrameBuffer* left, const FrameBuffer* right) const {
  if (!done_ || !left || !right || done_->left.get() != left || done_->right.get() != right) return nullptr;
  return &*done_;
}

}  // namespace rastray::viewer
