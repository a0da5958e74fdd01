// Running a third-party parser in a child process: rastray-import (src/import/) is started with posix_spawn,
// with a memory limit, a CPU-time limit and a fresh empty working folder, and its reply comes back through a
// pipe. A crash, an abort, a hang or a blow-up in the child ends that child, never rastray.
//
// Why posix_spawn and not fork: the caller may have threads (the viewer loads scenes while its render threads
// run, the tests run thread pools), and after fork() only async-signal-safe calls are allowed. posix_spawn
// runs nothing of ours between fork and exec; the child applies its own limits (apply_child_limits) as the
// first thing in main, before it reads any input.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

// Built with AddressSanitizer (g++ defines __SANITIZE_ADDRESS__, clang answers __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define RASTRAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RASTRAY_ASAN 1
#endif
#endif

namespace rastray {

struct ChildLimits {
  uint64_t memory_bytes = 2ull << 30;  // RLIMIT_AS (not under AddressSanitizer, which needs terabytes of it)
  int cpu_seconds = 60;  // RLIMIT_CPU: SIGXCPU at this many seconds of CPU time
  int wall_seconds = 120;  // the parent sends SIGKILL after this long
};

// The exit status rastray-import uses when an allocation failed (its new handler): the memory limit.
inline constexpr int kChildOutOfMemoryExit = 86;

struct ChildRun {
  enum class End { Exited, Signalled, TimedOut, ReplyTooLarge } end = End::Exited;
  int exit_code = 0;  // End::Exited
  int signal = 0;  // End::Signalled
  std::string reply;  // what the child wrote to its standard output (at most max_reply_bytes)
  std::string errors;  // the first 8 KiB of its standard error, for debugging only
};

// Runs `program` with `args` in a fresh scratch folder (removed afterwards), standard input from /dev/null,
// and waits for it, at most limits.wall_seconds. A reply longer than max_reply_bytes ends the child
// (End::ReplyTooLarge). The limits reach the child through RASTRAY_CHILD_LIMITS. Throws std::runtime_error
// when the child cannot be started at all.
ChildRun run_sandboxed(const std::filesystem::path& program, const std::vector<std::string>& args,
                       const ChildLimits& limits, uint64_t max_reply_bytes);

// Why a child did not give a reply: "killed by signal 11 (SIGSEGV)", "ran out of its 2.0 GiB memory limit",
// "took more than 60 s of CPU time", "took more than 120 s", "exited with status 3".
std::string child_failure(const ChildRun& run, const ChildLimits& limits);

// In the child: reads RASTRAY_CHILD_LIMITS (the defaults without it) and applies them with setrlimit, with no
// core files, no file of more than 0 bytes written, and at most 64 open files.
ChildLimits apply_child_limits();

// The child runs in its scratch folder, so it is given absolute paths (the working folder joined to a relative
// one); shown() takes that folder off the paths in its texts again, so that messages name the files as the
// user gave them.
struct ChildPath {
  std::filesystem::path open;  // what the child opens
  std::string prefix;  // "/the/working/folder/" when the given path was relative, else ""
  std::string shown(std::string text) const;
};
ChildPath child_path(const std::filesystem::path& given);

// rastray-import: $RASTRAY_IMPORT when set (for tests), else beside the running executable
// (/proc/self/exe's folder), else the build tree's (the test binaries live in build/tests).
std::filesystem::path importer_executable();

}  // namespace rastray
