// Every command that writes, interrupted (SIGINT, SIGTERM, SIGKILL) at moments spread over its run and
// most of all over its writing, and run out of room on a tiny tmpfs: afterwards its outputs are exactly
// the previous result set or exactly the new one (file list and bytes), no temporary is left (after a
// SIGKILL: none once the next run has swept), and the exit status says what happened.
//
// The ctest runs a few moments per command. RASTRAY_INTERRUPT_RUNS=N runs N per command (the long run,
// scripts/interrupt-test.sh), with moments drawn from a seed printed at the start (RASTRAY_INTERRUPT_SEED
// repeats one).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

using Clock = std::chrono::steady_clock;
using Files = std::map<std::string, std::string>;  // path under the watched folder -> bytes ("/" ends a folder)

// ------------------------------------------------------------------ running the CLI

struct CliRun {
  int status = 0;  // as from waitpid
  std::string err;
};

// The CLI with its own default signal handling, stdout and stderr into files; `sig` is sent `delay`
// seconds after the start (0: never). Started directly, not through a shell, so the signal reaches it.
CliRun run_cli_interrupted(const std::vector<std::string>& args, const std::filesystem::path& logs, int sig,
                           double delay, const std::string& display = "") {
  std::vector<std::string> all = {RASTRAY_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string out = (logs / "stdout").string(), err = (logs / "stderr").string();
  pid_t pid = ::fork();
  if (pid == 0) {
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
        e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (!display.empty()) ::setenv("DISPLAY", display.c_str(), 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  CliRun r;
  if (sig != 0) {
    auto until = Clock::now() + std::chrono::duration<double>(delay);
    while (Clock::now() < until) {
      if (::waitpid(pid, &r.status, WNOHANG) == pid) {
        r.err = read_bytes(err);
        return r;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(pid, sig);
  }
  auto deadline = Clock::now() + std::chrono::seconds(300);
  while (::waitpid(pid, &r.status, WNOHANG) != pid) {
    if (Clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &r.status, 0);
      ADD_FAILURE() << "the CLI did not end within 300 s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  r.err = read_bytes(err);
  return r;
}

// The viewer found no X server (an Xvfb under ctest sometimes does not answer): not the code under test.
bool no_display(const CliRun& r) { return r.err.find("cannot open a window") != std::string::npos; }

std::string describe(const CliRun& r) {
  if (WIFSIGNALED(r.status)) return "ended by signal " + std::to_string(WTERMSIG(r.status));
  return "exit " + std::to_string(WEXITSTATUS(r.status)) + ", stderr: " + r.err;
}

// ------------------------------------------------------------------ result sets on disk

bool is_temporary(const std::string& relative) {
  return relative.find(".tmp-") != std::string::npos || relative.find(".rastray.commit-") != std::string::npos;
}

Files snapshot(const std::filesystem::path& root) {
  Files files;
  std::error_code ec;
  if (!std::filesystem::exists(root, ec)) return files;
  for (auto it = std::filesystem::recursive_directory_iterator(root, ec); !ec && it != decltype(it)();
       it.increment(ec)) {
    std::string relative = std::filesystem::relative(it->path(), root).string();
    if (it->is_directory())
      files[relative + "/"] = "";
    else
      files[relative] = read_bytes(it->path());
  }
  return files;
}

std::vector<std::string> temporaries(const Files& files) {
  std::vector<std::string> found;
  for (const auto& [name, bytes] : files)
    if (is_temporary(name)) found.push_back(name);
  return found;
}

Files without_temporaries(Files files) {
  std::erase_if(files, [](const auto& f) { return is_temporary(f.first); });
  return files;
}

// A SIGKILL inside a commit's renames leaves the files not moved yet in `.rastray.commit-TOKEN/new/`, listed
// in its manifest; the next run into the folder moves them in and deletes nothing. The folder as it is then.
Files finished_commit(const Files& now) {
  Files result = without_temporaries(now);
  for (const auto& [name, bytes] : now) {
    size_t at = name.find(".rastray.commit-");
    if (at == std::string::npos) continue;
    std::string folder = name.substr(0, at), rest = name.substr(at);
    size_t slash = rest.find('/');
    if (slash == std::string::npos) continue;
    std::string inside = rest.substr(slash + 1);
    if (inside.rfind("new/", 0) == 0 && inside.size() > 4 && inside.back() != '/')
      result[folder + inside.substr(4)] = bytes;
  }
  return result;
}

// The files the killed commit was to remove (an earlier set's, which the new one does not have) stay after
// the recovery, listed in the new set's manifest (.rastray-COMMAND.files): the next run of the command removes
// them and writes its manifest anew. The folder as it is after that run, given the new set `new_set`.
Files after_the_next_run(Files files, const Files& new_set) {
  for (const auto& [name, bytes] : Files(files)) {
    std::string file = std::filesystem::path(name).filename().string();
    if (file.rfind(".rastray-", 0) != 0 || !file.ends_with(".files")) continue;
    std::string folder = name.substr(0, name.size() - file.size());
    std::istringstream listed(bytes);
    for (std::string n; std::getline(listed, n);)
      if (!n.empty() && n[0] != '#' && !new_set.count(folder + n)) files.erase(folder + n);
    if (new_set.count(name)) files[name] = new_set.at(name);
  }
  return files;
}

bool killed_in_commit(const Files& now) {
  return std::any_of(now.begin(), now.end(),
                     [](const auto& f) { return f.first.find(".rastray.commit-") != std::string::npos; });
}

void restore(const std::filesystem::path& root, const Files& files) {
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  for (const auto& [name, bytes] : files) {
    if (name.back() == '/')
      std::filesystem::create_directories(root / name);
    else
      write_bytes(root / name, bytes);
  }
}

// A file is complete in its own format (a new file whose bytes depend on timings is checked this way).
bool complete(const std::filesystem::path& name, const std::string& bytes) {
  std::string ext = name.extension().string();
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rastray-complete-check-" + std::to_string(::getpid()) + ext);
  write_bytes(path, bytes);
  try {
    if (ext == ".png") return read_png(path).width > 0;
    if (ext == ".pfm") return read_pfm(path).width > 0;
    if (ext == ".json") return !nlohmann::json::parse(bytes).is_null();
    if (ext == ".gif") return !bytes.empty() && bytes.back() == ';';
    return !bytes.empty() && bytes.back() == '\n';
  } catch (const std::exception&) {
    return false;
  }
}

enum class State { Old, New, Mixed };
const char* state_name(State s) {
  return s == State::Old ? "the old set" : s == State::New ? "the new set" : "a MIXED set";
}

// One command's two result sets: `old_files` as it was before the run, `new_files` from a run to the end.
// Files in `varying` hold timings: a new one must be complete and differ from the old, not equal the reference.
struct Sets {
  Files old_files, new_files;
  std::set<std::string> varying;

  State classify(const Files& now) const {
    Files files = without_temporaries(now);
    if (files == old_files) return State::Old;
    if (files.size() != new_files.size()) return State::Mixed;
    for (const auto& [name, bytes] : files) {
      auto ref = new_files.find(name);
      if (ref == new_files.end()) return State::Mixed;
      if (bytes == ref->second) continue;
      bool timed = varying.count(std::filesystem::path(name).filename().string()) > 0;
      auto old = old_files.find(name);
      if (!timed || (old != old_files.end() && old->second == bytes) || !complete(name, bytes)) return State::Mixed;
    }
    return State::New;
  }
};

// ------------------------------------------------------------------ the commands

// A command that writes: its arguments for the new and the old set (all outputs under the watched folder).
struct Command {
  std::string name;
  std::vector<std::string> new_args, old_args;
  std::set<std::string> varying;
  bool needs_display = false;
  int done_status = 0;  // the exit status of a run to the end (diff: 1, the images differ)
};

std::vector<Command> commands(const std::filesystem::path& w, const std::filesystem::path& inputs) {
  std::string scene = asset("scenes/default.json").string(), W = w.string(), in = inputs.string();
  auto sized = [](std::vector<std::string> args, const std::string& size) {
    args.insert(args.end(), {"--size", size});
    return args;
  };
  std::vector<Command> c;
  c.push_back(
      {"render",
       sized({"render", scene, "--renderer", "raytrace", "--out", W + "/img.png", "--depth", W + "/img.pfm"},
             "160x120"),
       sized({"render", scene, "--renderer", "raytrace", "--out", W + "/img.png", "--depth", W + "/img.pfm"}, "16x12"),
       {}});
  c.push_back({"compare",
               sized({"compare", "--left", "raytrace", "--right", "raster", "--out", W + "/out"}, "160x120"),
               sized({"compare", "--left", "raytrace", "--right", "raster", "--out", W + "/out"}, "16x12"),
               {"summary.json"}});
  c.push_back(
      {"step-frames",
       sized({"step", "--renderer", "raytrace", "--every", "300", "--frames", W + "/frames", "--gif", W + "/a.gif"},
             "40x30"),
       sized({"step", "--renderer", "raytrace", "--every", "100", "--frames", W + "/frames", "--gif", W + "/a.gif"},
             "40x30"),
       {}});
  c.push_back(
      {"step-single",
       sized({"step", "--renderer", "raster-naive", "--outer", "5", "--out", W + "/s.png", "--trace", W + "/t.jsonl"},
             "96x72"),
       sized({"step", "--renderer", "raster-naive", "--outer", "2", "--out", W + "/s.png", "--trace", W + "/t.jsonl"},
             "32x24"),
       {}});
  c.push_back({"accuracy",
               {"accuracy", "--size", "24x18", "--out", W + "/acc"},
               {"accuracy", "--size", "16x12", "--out", W + "/acc"},
               {"accuracy.json", "accuracy.csv", "accuracy.png", "accuracy_tolerance.png"}});
  c.push_back(
      {"bench",
       sized({"bench", "--runs", "1", "--warmup", "0", "--no-naive", "--loops", "raster,raytrace", "--out", W + "/b"},
             "48x48"),
       sized({"bench", "--runs", "1", "--warmup", "0", "--no-naive", "--loops", "raster,raytrace", "--out", W + "/b"},
             "16x16"),
       {"bench.json", "bench.csv"}});
  c.push_back({"diff",
               {"diff", in + "/a.png", in + "/b.png", "--out", W + "/heat.png"},
               {"diff", in + "/c.png", in + "/d.png", "--out", W + "/heat.png"},
               {},
               false,
               1});
  c.push_back({"view",
               sized({"view", "--frames", "1", "--screenshot", W + "/v.png"}, "64x48"),
               sized({"view", "--frames", "1", "--screenshot", W + "/v.png"}, "32x24"),
               {"v.png", "v.json"},
               true});
  return c;
}

// The diff inputs: two pairs of renders of different sizes.
void make_diff_inputs(const std::filesystem::path& inputs) {
  std::filesystem::create_directories(inputs);
  std::string scene = quote(asset("scenes/default.json"));
  for (auto [name, renderer, size] : {std::tuple{"a", "raster", "160x120"}, std::tuple{"b", "raytrace", "160x120"},
                                      std::tuple{"c", "raster", "16x12"}, std::tuple{"d", "raytrace", "16x12"}}) {
    CommandResult r = run_cli("render " + scene + " --renderer " + renderer + " --size " + size + " --out " +
                              quote(inputs / (std::string(name) + ".png")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
}

// An X server for the viewer, started once, on a display number of its own (a parallel test may start
// another): Xvfb writes the number to a pipe once it accepts connections, or exits when it is taken.
class XServer {
 public:
  XServer() {
    if (std::system("command -v Xvfb >/dev/null 2>&1") != 0) return;
    for (int attempt = 0; attempt < 20 && display_.empty(); ++attempt)
      start(":" + std::to_string(200 + (::getpid() * 7 + attempt) % 700));
  }
  ~XServer() { stop(); }
  // A display for one viewer run: a fresh server each time (under ctest an idle Xvfb was seen to end
  // within seconds, for reasons not found).
  const std::string& fresh_display() {
    stop();
    display_.clear();
    for (int attempt = 0; attempt < 20 && display_.empty(); ++attempt)
      start(":" + std::to_string(200 + (::getpid() * 7 + attempt * 13 + runs_++) % 700));
    return display_;
  }

 private:
  void start(const std::string& display) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      std::signal(SIGPIPE, SIG_IGN);  // Xvfb writes the number again when it resets: the pipe may be gone by then
      int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      std::string fd = std::to_string(fds[1]);
      ::execlp("Xvfb", "Xvfb", display.c_str(), "-displayfd", fd.c_str(), "-screen", "0", "1600x900x24", "-nolisten",
               "tcp", nullptr);
      ::_exit(127);
    }
    ::close(fds[1]);
    char buffer[16] = {};
    ssize_t n = ::read(fds[0], buffer, sizeof buffer - 1);
    ::close(fds[0]);
    if (n > 0)
      display_ = display;
    else
      stop();
  }
  void stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }
  pid_t pid_ = -1;
  int runs_ = 0;
  std::string display_;
};

// The viewer's runs need an X server, which under a loaded parallel ctest sometimes does not answer at
// all: the ctest leaves them out, the long run (or RASTRAY_INTERRUPT_VIEW=1) has them.
bool viewer_wanted() { return std::getenv("RASTRAY_INTERRUPT_RUNS") || std::getenv("RASTRAY_INTERRUPT_VIEW"); }

bool viewer_built() {
  return run_cli("view --help").exit_code == 0 && run_cli("view --help").out.find("screenshot") != std::string::npos;
}

// RASTRAY_INTERRUPT_ONLY=render,compare: only these commands (a long run in parts).
bool selected(const Command& c) {
  const char* only = std::getenv("RASTRAY_INTERRUPT_ONLY");
  if (!only) return true;
  std::string list = std::string(",") + only + ",";
  return list.find("," + c.name + ",") != std::string::npos;
}

int runs_per_command() {
  const char* n = std::getenv("RASTRAY_INTERRUPT_RUNS");
  return n ? std::max(1, std::atoi(n)) : 3;
}

// ------------------------------------------------------------------ the interrupt test

struct Tally {
  int runs = 0, interrupted = 0, completed = 0, old_sets = 0, new_sets = 0, mixed = 0, in_commit = 0, leftovers = 0,
      swept = 0;
};

class InterruptAndFullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir();
    w_ = dir_ / "w";
    logs_ = dir_ / "logs";
    std::filesystem::create_directories(logs_);
    make_diff_inputs(dir_ / "inputs");
  }
  // Runs `args` of `c` (see run_cli_interrupted); a viewer run that finds no X server (an Xvfb under ctest
  // sometimes does not answer) is tried again on a fresh one, up to five times.
  CliRun run(const Command& c, const std::vector<std::string>& args, int sig, double delay, XServer& x) {
    CliRun r;
    for (int attempt = 0; attempt < 5; ++attempt) {
      r = run_cli_interrupted(args, logs_, sig, delay, c.needs_display ? x.fresh_display() : "");
      if (!no_display(r)) break;
    }
    return r;
  }

  // The old and new sets of `c` in the watched folder, from runs to the end. Returns the seconds the new
  // run takes. Made once for both tests (the files do not name
  // the folder they are in).
  double make_sets(const Command& c, Sets& sets, XServer& x) {
    static std::map<std::string, std::pair<Sets, double>> made;
    if (auto it = made.find(c.name); it != made.end()) {
      sets = it->second.first;
      return it->second.second;
    }
    std::filesystem::remove_all(w_);
    std::filesystem::create_directories(w_);
    // The longer of two runs: the moments must reach the writing, which comes last.
    double seconds = 0;
    for (int pass = 0; pass < 2; ++pass) {
      auto start = Clock::now();
      CliRun done = run(c, c.new_args, 0, 0, x);
      EXPECT_TRUE(WIFEXITED(done.status) && WEXITSTATUS(done.status) == c.done_status)
          << c.name << ": " << describe(done);
      seconds = std::max(seconds, std::chrono::duration<double>(Clock::now() - start).count());
    }
    sets.new_files = snapshot(w_);
    std::filesystem::remove_all(w_);
    std::filesystem::create_directories(w_);
    CliRun done = run(c, c.old_args, 0, 0, x);
    EXPECT_TRUE(WIFEXITED(done.status) && WEXITSTATUS(done.status) == c.done_status)
        << c.name << ": " << describe(done);
    sets.old_files = snapshot(w_);
    sets.varying = c.varying;
    EXPECT_TRUE(temporaries(sets.new_files).empty() && temporaries(sets.old_files).empty());
    EXPECT_NE(sets.old_files, sets.new_files);
    made[c.name] = {sets, seconds};
    return seconds;
  }

  std::filesystem::path dir_, w_, logs_;
};

TEST_F(InterruptAndFullDisk, EveryInterruptLeavesTheOldSetOrTheNewOne) {
  XServer x;
  const bool viewer = viewer_wanted() && viewer_built() && !x.fresh_display().empty();
  const int runs = runs_per_command();
  const char* seed_text = std::getenv("RASTRAY_INTERRUPT_SEED");
  unsigned seed = seed_text ? unsigned(std::atoi(seed_text)) : runs > 6 ? unsigned(std::random_device{}()) : 14u;
  std::printf("seed %u, %d interrupted runs per command\n", seed, runs);
  std::mt19937 random(seed);
  std::map<std::string, Tally> tallies;
  for (const Command& c : commands(w_, dir_ / "inputs")) {
    if (!selected(c)) continue;
    if (c.needs_display && !viewer) {
      std::printf("%-12s skipped: %s\n", c.name.c_str(),
                  !viewer_wanted() ? "set RASTRAY_INTERRUPT_VIEW=1"
                  : viewer_built() ? "Xvfb did not start"
                                   : "no viewer in this build");
      continue;
    }
    SCOPED_TRACE(c.name);
    Sets sets;
    double whole = make_sets(c, sets, x);
    Tally& t = tallies[c.name];
    for (int i = 0; i < runs; ++i) {
      const int sig = std::array{SIGINT, SIGTERM, SIGKILL}[i % 3];
      // Half the moments anywhere in the run, half from 60 % of it to a little past its end, where the
      // files are written (a run takes a little more or less time each time).
      double u = i % 2 ? std::uniform_real_distribution<double>(0.6, 1.15)(random)
                       : std::uniform_real_distribution<double>(0, 1.0)(random);
      restore(w_, sets.old_files);
      CliRun r = run(c, c.new_args, sig, u * whole, x);
      if (no_display(r)) {
        std::printf("%s: the X server did not answer, run not counted\n", c.name.c_str());
        continue;
      }
      Files now = snapshot(w_);
      State state = sets.classify(now);
      if (state == State::Mixed && sig == SIGKILL && killed_in_commit(now)) {
        // Killed between the commit's first and last rename: the one window. What is left must be the
        // new set once the rest is moved in, as the next run does.
        Files after = after_the_next_run(finished_commit(now), sets.new_files);
        EXPECT_EQ(sets.classify(after), State::New) << "a commit cut short does not complete to the new set";
        ++t.in_commit;
        state = State::New;
      }
      std::vector<std::string> left = temporaries(now);
      SCOPED_TRACE("signal " + std::to_string(sig) + " at " + std::to_string(u * whole) + " s of " +
                   std::to_string(whole) + " s: " + describe(r) + ", " + state_name(state));
      ++t.runs;
      t.old_sets += state == State::Old;
      t.new_sets += state == State::New;
      t.mixed += state == State::Mixed;
      EXPECT_NE(state, State::Mixed);
      if (WIFSIGNALED(r.status)) {
        ++t.interrupted;
        EXPECT_EQ(WTERMSIG(r.status), sig);
      } else {
        ++t.completed;
        EXPECT_EQ(WEXITSTATUS(r.status), c.done_status)
            << "an interrupt must end the run by the signal, or come too late to matter";
        EXPECT_EQ(state, State::New);
      }
      if (!left.empty()) {
        EXPECT_EQ(sig, SIGKILL) << "SIGINT and SIGTERM must not leave " << left.front();
        if (sig != SIGKILL) ++t.leftovers;
        // Nothing can clean after SIGKILL: the next run into the folder sweeps what the killed one left.
        CliRun next = run(c, c.new_args, 0, 0, x);
        EXPECT_TRUE(WIFEXITED(next.status) && WEXITSTATUS(next.status) == c.done_status) << describe(next);
        Files swept = snapshot(w_);
        std::vector<std::string> still = temporaries(swept);
        EXPECT_TRUE(still.empty()) << "the next run did not sweep " << still.front();
        EXPECT_EQ(sets.classify(swept), State::New) << "the next run did not leave the new set";
        if (still.empty())
          ++t.swept;
        else
          ++t.leftovers;
      }
      if (HasFailure()) break;
    }
    std::printf(
        "%-12s %4d runs: %3d ended by the signal, %3d completed first; %3d old sets, %3d new, %d mixed "
        "(%d killed inside the commit, completed by the next run); %d killed runs left a staging folder "
        "(swept by the next run), %d leftovers\n",
        c.name.c_str(), t.runs, t.interrupted, t.completed, t.old_sets, t.new_sets, t.mixed, t.in_commit, t.swept,
        t.leftovers);
    std::fflush(stdout);
    if (HasFailure()) break;
  }
}

// ------------------------------------------------------------------ the full-disk test

// A tmpfs of `kib` KiB at `dir`, unmounted at the end; empty when it cannot be mounted.
class TinyDisk {
 public:
  TinyDisk(const std::filesystem::path& dir, size_t kib) : dir_(dir) {
    std::filesystem::create_directories(dir);
    std::string options = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_) why_ = std::strerror(errno);
  }
  ~TinyDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string why_;
};

// What a set takes on tmpfs: whole 4 KiB pages per file.
size_t kib_on_tmpfs(const Files& files) {
  size_t kib = 0;
  for (const auto& [name, bytes] : files) kib += (bytes.size() + 4095) / 4096 * 4;
  return kib;
}

TEST_F(InterruptAndFullDisk, AFullDiskLeavesTheOldSetAndSaysSo) {
  {
    TinyDisk probe(dir_ / "probe", 64);
    if (!probe.mounted())
      GTEST_SKIP() << "cannot mount a tmpfs here (" << probe.why() << "; the test needs root and CAP_SYS_ADMIN)";
  }
  XServer x;
  const bool viewer = viewer_wanted() && viewer_built() && !x.fresh_display().empty();
  for (const Command& c : commands(w_, dir_ / "inputs")) {
    if (!selected(c) || (c.needs_display && !viewer)) continue;
    SCOPED_TRACE(c.name);
    Sets sets;
    make_sets(c, sets, x);
    // Room for the old set and half of the new one (whole pages): the new one cannot be written beside the old.
    size_t kib = kib_on_tmpfs(sets.old_files) + kib_on_tmpfs(sets.new_files) / 8 * 4;
    for (bool with_old : {true, false}) {
      SCOPED_TRACE(with_old ? "over the old set" : "into an empty disk");
      std::filesystem::path mount_point = dir_ / "disk";
      // Into an empty disk: a 4 KiB filler beside, so even a set of one page finds no room.
      TinyDisk disk(mount_point, with_old ? kib : kib_on_tmpfs(sets.new_files) / 8 * 4 + 4);
      ASSERT_TRUE(disk.mounted()) << disk.why();
      if (!with_old) write_bytes(mount_point / "filler", std::string(4096, 'f'));
      std::filesystem::path w_on_disk = mount_point / "w";
      Command on_disk = c;
      for (auto* args : {&on_disk.new_args, &on_disk.old_args})
        for (std::string& a : *args)
          if (a.rfind(w_.string(), 0) == 0) a = w_on_disk.string() + a.substr(w_.string().size());
      Files before = with_old ? sets.old_files : Files{};
      restore(w_on_disk, before);
      CliRun r = run(c, on_disk.new_args, 0, 0, x);
      if (no_display(r)) {
        std::printf("%s: the X server did not answer, case not run\n", c.name.c_str());
        continue;
      }
      EXPECT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 1) << describe(r);
      EXPECT_TRUE(r.err.find("No space left on device") != std::string::npos ||
                  r.err.find("cut short") != std::string::npos)
          << r.err;
      EXPECT_TRUE(one_line(r.err));
      EXPECT_EQ(r.err.rfind("rastray", 0), 0u) << r.err;  // "rastray: ", or the viewer's "rastray view: "
      EXPECT_EQ(snapshot(w_on_disk), before) << "a failed write changed the folder";
      EXPECT_TRUE(temporaries(snapshot(mount_point)).empty());
      std::filesystem::remove(mount_point / "filler");
      std::printf("%-12s %s: %s", c.name.c_str(), with_old ? "over the old set" : "empty disk", r.err.c_str());
    }
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace rastray::test
