// Ctrl-C and kill: the process ends by the signal (the shell shows 130 / 143), but never while a
// result set is being written. OutputSet (common/util/output_set.h) holds the signals back while it has
// files staged and gives the set up when one arrives; this handler makes sure the signal is taken by
// the thread that writes files.
#pragma once

namespace rastray::cli {
// Call first thing in main, from the main thread. Signals the parent ignores (nohup, `cmd &` in a
// script) stay ignored.
void install_interrupt_handler();
}  // namespace rastray::cli
