#include "common/util/sandboxed_child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "common/util/input_file.h"

extern char** environ;

namespace rastray {

namespace {

constexpr const char* kLimitsVariable = "RASTRAY_CHILD_LIMITS";
constexpr size_t kMaxErrorBytes = 8192;

// Both ends close on exec, so a child that another thread spawns meanwhile does not hold them open.
struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    read = fds[0];
    write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

// A fresh empty folder under $TMPDIR (else /tmp), removed with whatever the child left in it.
struct ScratchFolder {
  std::filesystem::path path;
  ScratchFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/rastray-import-XXXXXX";
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot make a scratch folder (" + pattern + "): " + std::strerror(errno));
    path = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

// The parent's environment with the limits added (and, under AddressSanitizer, a resident-memory cap in
// place of the address-space limit the sanitizer cannot run with).
std::vector<std::string> child_environment(const ChildLimits& limits) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e)
    if (std::strncmp(*e, kLimitsVariable, std::strlen(kLimitsVariable)) != 0) env.push_back(*e);
  env.push_back(std::string(kLimitsVariable) + "=" + std::to_string(limits.memory_bytes) + "," +
                std::to_string(limits.cpu_seconds));
#if defined(RASTRAY_ASAN)
  const std::string cap = "hard_rss_limit_mb=" + std::to_string(limits.memory_bytes >> 20);
  bool found = false;
  for (std::string& e : env)
    if (e.rfind("ASAN_OPTIONS=", 0) == 0) {
      e += ":" + cap;
      found = true;
    }
  if (!found) env.push_back("ASAN_OPTIONS=" + cap);
#endif
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

pid_t spawn(const std::filesystem::path& program, std::vector<std::string> argv, const ChildLimits& limits,
            const ScratchFolder& scratch, const Pipe& out, const Pipe& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out.write, 1);
  posix_spawn_file_actions_adddup2(&actions, err.write, 2);
  posix_spawn_file_actions_addchdir_np(&actions, scratch.path.c_str());
  std::vector<std::string> env = child_environment(limits);
  std::vector<char*> argp = pointers(argv), envp = pointers(env);
  pid_t pid = -1;
  int status = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) throw std::runtime_error("cannot start " + program.string() + " (" + std::strerror(status) + ")");
  return pid;
}

// Reads both pipes until they close or the deadline passes; false when the deadline passed first.
bool collect(Pipe& out, Pipe& err, ChildRun& run, uint64_t max_reply_bytes,
             std::chrono::steady_clock::time_point deadline) {
  char buffer[65536];
  while (out.read >= 0 || err.read >= 0) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd fds[2] = {{out.read, POLLIN, 0}, {err.read, POLLIN, 0}};
    int ready = ::poll(fds, 2, int(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    for (int k = 0; k < 2 && ready > 0; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      Pipe& pipe = k == 0 ? out : err;
      if (n <= 0) {
        pipe.close_read();
        continue;
      }
      std::string& into = k == 0 ? run.reply : run.errors;
      if (k == 0 && run.reply.size() + size_t(n) > max_reply_bytes) {
        run.end = ChildRun::End::ReplyTooLarge;
        return true;
      }
      if (k == 1) n = ssize_t(std::min(size_t(n), kMaxErrorBytes - std::min(kMaxErrorBytes, run.errors.size())));
      into.append(buffer, size_t(n));
    }
  }
  return true;
}

// Waits for the child to end, killing it at the deadline (or at once when `kill_now`).
int reap(pid_t pid, bool kill_now, std::chrono::steady_clock::time_point deadline, bool& timed_out) {
  if (kill_now) ::kill(pid, SIGKILL);
  for (;;) {
    int status = 0;
    pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (std::chrono::steady_clock::now() >= deadline) {
      timed_out = true;
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::string signal_name(int s) {
  switch (s) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGXCPU:
      return "SIGXCPU";
    case SIGXFSZ:
      return "SIGXFSZ";
    case SIGTERM:
      return "SIGTERM";
    case SIGPIPE:
      return "SIGPIPE";
    case SIGTRAP:
      return "SIGTRAP";
    default:
      return "signal " + std::to_string(s);
  }
}

}  // namespace

ChildRun run_sandboxed(const std::filesystem::path& program, const std::vector<std::string>& args,
                       const ChildLimits& limits, uint64_t max_reply_bytes) {
  ScratchFolder scratch;
  Pipe out, err;
  std::vector<std::string> argv{program.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limits.wall_seconds);
  pid_t pid = spawn(program, argv, limits, scratch, out, err);
  out.close_write();
  err.close_write();
  ChildRun run;
  bool in_time = collect(out, err, run, max_reply_bytes, deadline);
  bool timed_out = !in_time;
  int status = reap(pid, !in_time || run.end == ChildRun::End::ReplyTooLarge, deadline, timed_out);
  if (run.end == ChildRun::End::ReplyTooLarge) return run;
  if (timed_out) {
    run.end = ChildRun::End::TimedOut;
  } else if (WIFSIGNALED(status)) {
    run.end = ChildRun::End::Signalled;
    run.signal = WTERMSIG(status);
  } else {
    run.end = ChildRun::End::Exited;
    run.exit_code = WEXITSTATUS(status);
  }
  return run;
}

std::string child_failure(const ChildRun& run, const ChildLimits& limits) {
  switch (run.end) {
    case ChildRun::End::TimedOut:
      return "took more than " + std::to_string(limits.wall_seconds) + " s";
    case ChildRun::End::ReplyTooLarge:
      return "its reply was larger than the limit";
    case ChildRun::End::Signalled:
      if (run.signal == SIGXCPU) return "took more than " + std::to_string(limits.cpu_seconds) + " s of CPU time";
      return "killed by signal " + std::to_string(run.signal) + " (" + signal_name(run.signal) + ")";
    case ChildRun::End::Exited:
      if (run.exit_code == kChildOutOfMemoryExit)
        return "ran out of its " + byte_size_text(limits.memory_bytes) + " memory limit";
      return "exited with status " + std::to_string(run.exit_code) + " without a reply";
  }
  return "failed";
}

ChildLimits apply_child_limits() {
  ChildLimits limits;
  if (const char* text = std::getenv(kLimitsVariable)) {
    unsigned long long memory = 0;
    int cpu = 0;
    if (std::sscanf(text, "%llu,%d", &memory, &cpu) == 2 && memory > 0 && cpu > 0) {
      limits.memory_bytes = memory;
      limits.cpu_seconds = cpu;
    }
  }
  auto set = [](int resource, rlim_t soft, rlim_t hard) {
    rlimit r{soft, hard};
    ::setrlimit(resource, &r);
  };
#if !defined(RASTRAY_ASAN)
  set(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
#endif
  set(RLIMIT_CPU, rlim_t(limits.cpu_seconds), rlim_t(limits.cpu_seconds) + 1);  // SIGXCPU, then SIGKILL
  set(RLIMIT_FSIZE, 0, 0);
  set(RLIMIT_CORE, 0, 0);
  set(RLIMIT_NOFILE, 64, 64);
  return limits;
}

ChildPath child_path(const std::filesystem::path& given) {
  if (given.is_absolute()) return {given, ""};
  std::error_code ec;
  std::filesystem::path cwd = std::filesystem::current_path(ec);
  if (ec || cwd == "/") return {std::filesystem::path("/") / given, ec ? "" : "/"};
  return {cwd / given, cwd.string() + "/"};
}

std::string ChildPath::shown(std::string text) const {
  if (prefix.empty() || prefix == "/") return text;
  for (size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at))
    text.erase(at, prefix.size());
  return text;
}

std::filesystem::path importer_executable() {
  if (const char* path = std::getenv("RASTRAY_IMPORT"); path && *path) return path;
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path beside = self.parent_path() / "rastray-import";
    if (std::filesystem::is_regular_file(beside, ec)) return beside;
  }
#ifdef RASTRAY_IMPORTER_BUILD_PATH
  return RASTRAY_IMPORTER_BUILD_PATH;
#else
  return self.parent_path() / "rastray-import";
#endif
}

}  // namespace rastray
