#include "cli/interrupt.h"

#include <pthread.h>
#include <unistd.h>
#include <csignal>
#include <cstring>
#include <initializer_list>

namespace rastray::cli {

namespace {

// A signal handler has no arguments to carry it: the thread that writes outputs, set once in main.
pthread_t g_main_thread;

void on_terminate(int sig) {
  if (!pthread_equal(pthread_self(), g_main_thread)) {
    // A worker (or a library's thread) took it: pass it on. If the main thread is writing a result set
    // it holds the signal back, gives the set up at its next file, and takes it once the staging is gone.
    pthread_kill(g_main_thread, sig);
    return;
  }
  const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "SIGQUIT";
  char message[200] = "rastray: interrupted (";
  std::strcat(message, name);
  std::strcat(message, "); the outputs are as they were, or all new if writing had finished\n");
  ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
  (void)ignored;
  // End by the signal itself, so a calling shell or make sees an interrupt, not an ordinary failure.
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void install_interrupt_handler() {
  g_main_thread = pthread_self();
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction current {};
    sigaction(sig, nullptr, &current);
    if (current.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_terminate;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace rastray::cli
