// An interrupted run (Ctrl-C, kill) leaves the previous outputs or complete new ones: never a
// truncated PNG, PFM or JSON, and no temporary file behind. The CLI is started with fork/exec and
// sent SIGINT or SIGTERM while it renders (its worker threads are up) and, in a sweep of delays,
// while it writes.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <map>
#include <thread>
#include <nlohmann/json.hpp>

#include "badinput/bad_input_support.h"
#include "common/image_io.h"

namespace rastray::test {
namespace {

using Clock = std::chrono::steady_clock;

// Starts the CLI with default signal handling (a test runner may ignore SIGINT), output to `log`.
pid_t spawn_cli(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> all = {RASTRAY_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for the process; kills it (and fails) when it outlives `limit`.
int wait_for(pid_t pid, std::chrono::seconds limit) {
  auto deadline = Clock::now() + limit;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "the CLI did not end within " << limit.count() << " s of being signalled";
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status;
}

// Waits until the process renders: its worker threads exist (so main() has long installed its
// signal handler), but at least `at_least`. On a loaded machine starting the process can take longer.
void wait_until_rendering(pid_t pid, std::chrono::milliseconds at_least) {
  auto start = Clock::now();
  std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
  while (Clock::now() - start < std::chrono::seconds(20)) {
    std::error_code ec;
    size_t threads = 0;
    for (auto it = std::filesystem::directory_iterator(tasks, ec); !ec && it != std::filesystem::directory_iterator(); ++it)
      ++threads;
    if (threads >= 2 && Clock::now() - start >= at_least) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

const std::vector<std::string> kCompareOutputs = {"left.png",        "right.png",          "left_depth.pfm", "right_depth.pfm",
                                                  "depth_diff.png", "side_by_side.png", "summary.json"};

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
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = read_bytes(e.path());
  return files;
}

std::vector<std::string> compare_args(const std::string& left, const std::string& right, const std::string& size,
                                      const std::filesystem::path& out) {
  return {"compare", "--left", left, "--right", right, "--size", size, "--out", out.string()};
}

void run_to_completion(const std::vector<std::string>& args, const std::filesystem::path& log) {
  int status = wait_for(spawn_cli(args, log), std::chrono::seconds(300));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_bytes(log);
}

class InterruptedRender : public ::testing::TestWithParam<int> {};

TEST_P(InterruptedRender, LeavesThePreviousOutputsUntouched) {
  const int sig = GetParam();
  auto dir = temp_dir();
  auto out = dir / "out";
  run_to_completion(compare_args("raytrace", "raytrace-naive", "48x36", out), dir / "first.log");
  expect_complete_outputs(out);
  auto before = snapshot(out);

  // The naive loops at 800x600 take many seconds: the signal lands while they render.
  pid_t pid = spawn_cli(compare_args("raster-naive", "raytrace-naive", "800x600", out), dir / "second.log");
  wait_until_rendering(pid, std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, sig), 0);
  int status = wait_for(pid, std::chrono::seconds(30));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status << ": " << read_bytes(dir / "second.log");
  EXPECT_NE(read_bytes(dir / "second.log").find("rastray: interrupted"), std::string::npos) << read_bytes(dir / "second.log");
  EXPECT_EQ(snapshot(out), before) << "an interrupted run changed the previous outputs";
  expect_complete_outputs(out);
}

TEST_P(InterruptedRender, RenderKeepsItsPreviousPng) {
  const int sig = GetParam();
  auto dir = temp_dir();
  write_png(dir / "out.png", Image8(8, 8, glm::u8vec3(1, 2, 3)));
  std::string before = read_bytes(dir / "out.png");
  pid_t pid = spawn_cli({"render", "--renderer", "raytrace-naive", "--size", "800x600", "--out", (dir / "out.png").string(),
                         (asset("scenes/default.json")).string()},
                        dir / "render.log");
  wait_until_rendering(pid, std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, sig), 0);
  int status = wait_for(pid, std::chrono::seconds(30));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << read_bytes(dir / "render.log");
  EXPECT_NE(read_bytes(dir / "render.log").find("rastray: interrupted"), std::string::npos) << read_bytes(dir / "render.log");
  EXPECT_EQ(read_bytes(dir / "out.png"), before);
  EXPECT_TRUE(temp_files_in(dir).empty());
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptedRender, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// Signals at a sweep of moments through a whole run, most of them inside the writing of the seven
// outputs: whatever the moment, every file is complete and no temporary file is left.
TEST(InterruptedWrites, EveryMomentLeavesCompleteFiles) {
  auto dir = temp_dir();
  auto out = dir / "out";
  auto args = compare_args("raytrace", "raytrace", "480x360", out);
  auto start = Clock::now();
  run_to_completion(args, dir / "first.log");
  double whole = std::chrono::duration<double>(Clock::now() - start).count();
  expect_complete_outputs(out);

  constexpr int kMoments = 16;
  int interrupted = 0;
  for (int i = 0; i < kMoments; ++i) {
    // From early in the render to just past the end: the later moments fall inside the writes.
    double delay = whole * (0.05 + 1.0 * i / (kMoments - 1));
    pid_t pid = spawn_cli(args, dir / "sweep.log");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, i % 2 ? SIGINT : SIGTERM);
    int status = wait_for(pid, std::chrono::seconds(60));
    if (WIFSIGNALED(status)) ++interrupted;
    SCOPED_TRACE("signal after " + std::to_string(delay) + " s of a " + std::to_string(whole) + " s run");
    expect_complete_outputs(out);
    if (HasFailure()) break;
  }
  RecordProperty("interrupted_runs", interrupted);
  EXPECT_GT(interrupted, 0) << "no run was interrupted: the sweep tested nothing";
}

}  // namespace
}  // namespace rastray::test
