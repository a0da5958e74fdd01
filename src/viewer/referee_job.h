// The exact referee on the viewer's two final frames (compare/mismatch.h's classify_mismatches: each
// disagreeing pixel's class and which side is right), run off the UI thread: it takes from a millisecond
// to a second, and the window stays responsive meanwhile. Once per new pair of frames, never per UI frame.
#pragma once
#include <future>
#include <memory>
#include <optional>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "compare/mismatch.h"

namespace rastray::viewer {

struct RefereeInputs {
  std::shared_ptr<const Scene> scene;  // what both frames were rendered from (camera included)
  std::shared_ptr<const FrameBuffer> left, right;  // complete frames
  SideFacts sides;  // what each side is (renderers/side_description.h)
  int threads = 0;  // as RenderOptions::threads
};

struct RefereeResult {
  std::shared_ptr<const FrameBuffer> left, right;  // the frames judged
  MismatchReport report;
  double seconds = 0;  // classify_mismatches' own time
};

class RefereeJob {
 public:
  RefereeJob() = default;
  RefereeJob(const RefereeJob&) = delete;
  RefereeJob& operator=(const RefereeJob&) = delete;
  ~RefereeJob();  // waits for a judgement under way (its frames and scene are held by it)

  // Judges these frames unless they are judged or being judged already. While one runs, the newest
  // request waits for it, and replaces any request waiting before it.
  void request(RefereeInputs inputs);
  // Takes a finished judgement and starts a waiting request. True when a judgement arrived.
  bool poll();
  bool running() const { return running_.valid(); }
  // The latest judgement if it is of exactly these two frames, else nullptr.
  const RefereeResult* result_for(const FrameBuffer* left, const FrameBuffer* right) const;

 private:
  void start(RefereeInputs inputs);

  std::future<RefereeResult> running_;
  std::shared_ptr<const FrameBuffer> running_left_, running_right_;
  std::optional<RefereeInputs> waiting_;
  std::optional<RefereeResult> done_;
};

}  // namespace rastray::viewer
