// An interrupted run (Ctrl-C, kill) leaves the previous outputs or complete new ones: never a
// truncated PNG, PFM or JSON, and no temporary file behind. The CLI runs on a pseudo-terminal, so it
// prints its progress lines ("rendering left: ...") as it does for a user at a terminal; a signal is
// sent only once such a line has arrived, i.e. once main() has installed its handler, the scene is
// loaded and the render has begun. No test guesses how long start-up takes on a loaded machine.
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

using Clock = std::chrono::steady_clock;

// The CLI on a pseudo-terminal (stdin, stdout and stderr), with default signal handling (a test
// runner may ignore or block SIGINT). Everything it prints is collected in `output`.
class CliOnTerminal {
 public:
  explicit CliOnTerminal(const std::vector<std::string>& args) {
    std::vector<std::string> all = {RASTRAY_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    struct winsize size {};
    size.ws_row = 24;
    size.ws_col = 200;
    pid_ = ::forkpty(&master_, nullptr, nullptr, &size);
    if (pid_ == 0) {
      for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, SIG_DFL);
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    if (pid_ < 0) ADD_FAILURE() << "forkpty: " << std::strerror(errno);
  }
  CliOnTerminal(const CliOnTerminal&) = delete;
  CliOnTerminal& operator=(const CliOnTerminal&) = delete;
  ~CliOnTerminal() {
    if (!reaped_ && pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) ::close(master_);
  }

  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads what the CLI printed until `text` appears (true) or the CLI closes the terminal or `limit`
  // passes (false).
  bool wait_for_output(const std::string& text, std::chrono::seconds limit) {
    auto deadline = Clock::now() + limit;
    while (output_.find(text) == std::string::npos) {
      if (Clock::now() > deadline || !read_some(std::chrono::milliseconds(100)))
        return output_.find(text) != std::string::npos;
    }
    return true;
  }

  // Drains the output and waits for the process; kills it (and fails) when it outlives `limit`.
  int wait(std::chrono::seconds limit) {
    auto deadline = Clock::now() + limit;
    int status = 0;
    while (true) {
      read_some(std::chrono::milliseconds(20));
      pid_t done = ::waitpid(pid_, &status, WNOHANG);
      if (done == pid_) break;
      if (Clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        ADD_FAILURE() << "the CLI did not end within " << limit.count() << " s";
        break;
      }
    }
    reaped_ = true;
    // What is left on the terminal; it reports end of file once the CLI's side is closed.
    auto drain_deadline = Clock::now() + std::chrono::seconds(5);
    while (read_some(std::chrono::milliseconds(50)) && Clock::now() < drain_deadline) {}
    return status;
  }

 private:
  // One read from the terminal, waiting up to `timeout`; false once the other side is closed.
  bool read_some(std::chrono::milliseconds timeout) {
    if (eof_) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    struct pollfd p {
      master_, POLLIN, 0
    };
    int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (ready <= 0) return ready == 0 || errno == EINTR;
    char buffer[4096];
    ssize_t n = ::read(master_, buffer, sizeof buffer);
    if (n > 0) {
      output_.append(buffer, static_cast<size_t>(n));
      return true;
    }
    if (n < 0 && errno == EINTR) return true;
    eof_ = true;  // EIO: every copy of the terminal's other side is closed (the CLI has ended)
    return false;
  }

  pid_t pid_ = -1;
  int master_ = -1;
  bool reaped_ = false, eof_ = false;
  std::string output_;
};

// What the CLI prints (on a terminal) once it has started to render.
constexpr const char* kRendering = "rendering";

const std::vector<std::string> kCompareOutputs = {
    "left.png", "right.png", "left_depth.pfm", "right_depth.pfm", "depth_diff.png", "side_by_side.png", "summary.json"};

// Every output in `dir` is complete: PNGs decode, depths match the image size, the summary parses.
void expect_complete_outputs(const std::filesystem::path& dir) {
  EXPECT_TRUE(temp_files_in(dir).empty()) << "a temporary file was left in " << dir;
  for (const std::string& name : kCompareOutputs) {
    std::filesystem::path p = dir / name;
    ASSERT_TRUE(std::filesystem::exists(p)) << name << " is gone";
    SCOPED_TRACE(name);
    try {
      if (p.extension() == ".png") {
        ImageRGBA8 image = read_png(p);
        EXPECT_GT(image.width, 0);
      } else if (p.extension() == ".pfm") {
        DepthImage depth = read_pfm(p);
        ImageRGBA8 left = read_png(dir / "left.png");
        EXPECT_EQ(depth.width * depth.height, left.width * left.height);
      } else {
        nlohmann::json summary = nlohmann::json::parse(read_bytes(p));
        EXPECT_TRUE(summary.contains("diff"));
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << " is not complete: " << e.what();
    }
  }
}

std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files[e.path().filename().string()] = read_bytes(e.path());
  return files;
}

std::vector<std::string> compare_args(const std::string& left, const std::string& right, const std::string& size,
                                      const std::filesystem::path& out) {
  return {"compare", "--left", left, "--right", right, "--size", size, "--out", out.string()};
}

// Runs the CLI to its end; returns the seconds from its first progress line to its end.
double run_to_completion(const std::vector<std::string>& args) {
  CliOnTerminal cli(args);
  EXPECT_TRUE(cli.wait_for_output(kRendering, std::chrono::seconds(300))) << cli.output();
  auto ready = Clock::now();
  int status = cli.wait(std::chrono::seconds(300));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cli.output();
  return std::chrono::duration<double>(Clock::now() - ready).count();
}

// Sends `sig` once the CLI renders; it must end by that signal, after saying so.
void interrupt_while_rendering(const std::vector<std::string>& args, int sig) {
  CliOnTerminal cli(args);
  ASSERT_TRUE(cli.wait_for_output(kRendering, std::chrono::seconds(120))) << "the render never began: " << cli.output();
  ASSERT_EQ(::kill(cli.pid(), sig), 0);
  int status = cli.wait(std::chrono::seconds(60));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status << ": " << cli.output();
  EXPECT_NE(cli.output().find("rastray: interrupted"), std::string::npos) << cli.output();
}

class InterruptedRender : public ::testing::TestWithParam<int> {};

TEST_P(InterruptedRender, LeavesThePreviousOutputsUntouched) {
  const int sig = GetParam();
  auto dir = temp_dir();
  auto out = dir / "out";
  run_to_completion(compare_args("raytrace", "raytrace-naive", "48x36", out));
  expect_complete_outputs(out);
  auto before = snapshot(out);

  // The naive loops at 800x600 take many seconds: the signal lands while they render.
  interrupt_while_rendering(compare_args("raster-naive", "raytrace-naive", "800x600", out), sig);
  EXPECT_EQ(snapshot(out), before) << "an interrupted run changed the previous outputs";
  expect_complete_outputs(out);
}

TEST_P(InterruptedRender, RenderKeepsItsPreviousPng) {
  const int sig = GetParam();
  auto dir = temp_dir();
  write_png(dir / "out.png", Image8(8, 8, glm::u8vec3(1, 2, 3)));
  std::string before = read_bytes(dir / "out.png");
  interrupt_while_rendering({"render", "--renderer", "raytrace-naive", "--size", "800x600", "--out",
                             (dir / "out.png").string(), (asset("scenes/default.json")).string()},
                            sig);
  EXPECT_EQ(read_bytes(dir / "out.png"), before);
  EXPECT_TRUE(temp_files_in(dir).empty());
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptedRender, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// Signals at a sweep of moments through a whole run, most of them inside the writing of the seven
// outputs: whatever the moment, every file is complete and no temporary file is left. The moments are
// counted from the run's first progress line (its handler is installed by then), so every signal that
// ends the run is one the CLI reports.
TEST(InterruptedWrites, EveryMomentLeavesCompleteFiles) {
  auto dir = temp_dir();
  auto out = dir / "out";
  auto args = compare_args("raytrace", "raytrace", "480x360", out);
  double whole = run_to_completion(args);
  expect_complete_outputs(out);

  constexpr int kMoments = 16;
  int interrupted = 0;
  for (int i = 0; i < kMoments; ++i) {
    // From early in the render to just past the end: the later moments fall inside the writes.
    double delay = whole * (0.05 + 1.0 * i / (kMoments - 1));
    CliOnTerminal cli(args);
    ASSERT_TRUE(cli.wait_for_output(kRendering, std::chrono::seconds(120))) << cli.output();
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(cli.pid(), i % 2 ? SIGINT : SIGTERM);
    int status = cli.wait(std::chrono::seconds(60));
    SCOPED_TRACE("signal " + std::to_string(delay) + " s into a " + std::to_string(whole) + " s render and write");
    if (WIFSIGNALED(status)) {
      ++interrupted;
      EXPECT_NE(cli.output().find("rastray: interrupted"), std::string::npos) << cli.output();
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cli.output();
    }
    expect_complete_outputs(out);
    if (HasFailure()) break;
  }
  RecordProperty("interrupted_runs", interrupted);
  EXPECT_GT(interrupted, 0) << "no run was interrupted: the sweep tested nothing";
}

}  // namespace
}  // namespace rastray::test
