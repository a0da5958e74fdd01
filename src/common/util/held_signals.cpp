#include "common/util/held_signals.h"

#include <pthread.h>
#include <initializer_list>

namespace rastray {

namespace {
constexpr int kTerminationSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
}

HeldSignals::HeldSignals() {
  sigset_t held;
  sigemptyset(&held);
  for (int s : kTerminationSignals) sigaddset(&held, s);
  pthread_sigmask(SIG_BLOCK, &held, &previous_);
}

HeldSignals::~HeldSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

int HeldSignals::pending_signal() {
  sigset_t pending;
  if (sigpending(&pending) != 0) return 0;
  for (int s : kTerminationSignals) {
    if (!sigismember(&pending, s)) continue;
    // A blocked signal stays pending even when its disposition is "ignore": it will be dropped, not delivered.
    struct sigaction current {};
    if (sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    return s;
  }
  return 0;
}

void HeldSignals::throw_if_interrupted() {
  if (pending_signal() != 0) throw Interrupted();
}

}  // namespace rastray
