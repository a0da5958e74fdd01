#include "cli/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/image/image_io.h"

extern char** environ;

namespace rastray::cli {

namespace {

// gnuplot with stdout and stderr into `log`, in a child that takes the default signals (the writer holds
// them back): posix_spawn rather than system(), which would ignore SIGINT meanwhile and drop a held one.
int spawn_gnuplot(const std::filesystem::path& script, const std::filesystem::path& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::string program = "gnuplot", path = script.string();
  char* argv[] = {program.data(), path.data(), nullptr};
  pid_t pid = 0;
  int error = posix_spawnp(&pid, "gnuplot", &files, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string first_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t^") != std::string::npos) return line;
  return "";
}

}  // namespace

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((std::filesystem::path(dir) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

std::string gnuplot_quote(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? '\'' : c;
  return q + "\"";
}

void plot_into(OutputSet& set, const std::filesystem::path& png, const std::string& script) {
  std::filesystem::path folder = png.has_parent_path() ? png.parent_path() : std::filesystem::path(".");
  std::string stem = png.stem().string();
  std::filesystem::path script_path = set.scratch_path(folder, stem + ".gp"),
                        log = set.scratch_path(folder, stem + ".log");
  {
    std::ofstream out(script_path);
    out << script;
    if (!out.flush())
      throw std::runtime_error(png.string() + ": cannot write the gnuplot script: " + std::strerror(errno));
  }
  int status = spawn_gnuplot(script_path, log);
  HeldSignals::throw_if_interrupted();  // gnuplot may have been stopped by the same Ctrl-C
  if (status != 0)
    throw std::runtime_error(png.string() + ": gnuplot failed: " + (status < 0 ? "it could not run" : first_line(log)));
  try {
    read_png(set.stage_path(png));  // a full disk can leave gnuplot's PNG cut short without an error
  } catch (const std::exception&) {
    std::string message = first_line(log);
    throw std::runtime_error(png.string() + ": gnuplot's image is cut short (" +
                             (message.empty() ? std::string("is the disk full?") : message) + ")");
  }
  set.adopt(png);
}

}  // namespace rastray::cli
