// Ctrl-C, kill and hang-up held back while a command writes its outputs: a signal that arrives meanwhile
// stays pending, the writer notices it at its next file (pending_signal) and gives up cleanly, and the
// signal takes effect when the hold ends, after the temporaries are gone.
#pragma once
#include <csignal>
#include <stdexcept>

namespace rastray {

// Thrown by a writer that found a termination signal pending: unwinding removes what it staged, and the
// signal is delivered when the HeldSignals is destroyed.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// Blocks SIGINT, SIGTERM, SIGHUP and SIGQUIT in the calling thread for its lifetime.
class HeldSignals {
 public:
  HeldSignals();
  ~HeldSignals();
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;
  // A held signal waiting to be delivered, one that is not ignored (nohup): its number, or 0.
  static int pending_signal();
  // Throws Interrupted when pending_signal() is not 0.
  static void throw_if_interrupted();

 private:
  sigset_t previous_;
};

}  // namespace rastray
