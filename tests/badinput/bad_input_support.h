// Helpers for the bad-input tests: writing bad files, running the CLI (also as an unprivileged user,
// so permission tests mean something when the suite runs as root), and checking the one-line error.
#pragma once
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/test_support.h"

namespace rastray::test {

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Appended piece by piece: "'" + p.string() + "'" trips a false -Wrestrict in g++ 12 at -O3.
inline std::string quote(const std::filesystem::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

// A triangle OBJ with `extra` appended (faces, broken lines, ...).
inline std::string triangle_obj(const std::string& extra = "") {
  return "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + extra;
}

// Running as root ignores file permissions; then the CLI runs as "nobody" through setpriv.
inline bool running_as_root() { return ::geteuid() == 0; }
inline bool can_drop_privileges() { return std::system("command -v setpriv >/dev/null 2>&1") == 0; }

// The CLI with the given arguments, unprivileged when this process is root.
inline CommandResult run_cli_unprivileged(const std::string& args, const std::filesystem::path& scratch) {
  if (!running_as_root()) return run_cli(args);
  auto out = scratch / "unprivileged.out", err = scratch / "unprivileged.err";
  std::string cmd = "setpriv --reuid=65534 --regid=65534 --clear-groups \"" + std::string(RASTRAY_CLI) + "\" " + args +
                    " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// stderr is exactly one line.
inline ::testing::AssertionResult one_line(const std::string& err) {
  if (err.empty() || err.back() != '\n' || err.find('\n') != err.size() - 1)
    return ::testing::AssertionFailure() << "expected exactly one line on stderr, got:\n" << err;
  return ::testing::AssertionSuccess();
}

// Exit status 2 and one line on stderr that contains every fragment (the file, what was wrong).
inline void expect_bad_input(const CommandResult& r, std::initializer_list<std::string> fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(one_line(r.err));
  for (const std::string& f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << "missing \"" << f << "\" in: " << r.err;
}

// Exit 0 and exactly one warning line on stderr containing every fragment.
inline void expect_one_warning(const CommandResult& r, std::initializer_list<std::string> fragments) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(one_line(r.err));
  EXPECT_EQ(r.err.rfind("warning: ", 0), 0u) << r.err;
  for (const std::string& f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << "missing \"" << f << "\" in: " << r.err;
}

// Names in a folder that look like a result set's staging area (".rastray.tmp-XXXXXX", or
// ".rastray.commit-XXXXXX" while it is moved in) or an earlier version's temporary file (".name.tmp-PID-XXXX").
inline std::vector<std::string> temp_files_in(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos || name.find(".rastray.commit-") != std::string::npos)
      found.push_back(name);
  }
  return found;
}

}  // namespace rastray::test

namespace rastray::test {

// `rastray render SCENE` into dir/out.png, which holds a previous output beforehand: a bad scene must
// leave it exactly as it was (never truncated, never replaced).
inline CommandResult render_keeping_previous(const std::filesystem::path& scene, const std::filesystem::path& dir,
                                             const std::string& extra_args = "") {
  const std::string previous = "previous output, not a PNG";
  write_bytes(dir / "out.png", previous);
  CommandResult r = run_cli("render " + quote(scene) + " --renderer raytrace --size 32x24 --out " +
                            quote(dir / "out.png") + " " + extra_args);
  if (r.exit_code != 0) {
    EXPECT_EQ(read_bytes(dir / "out.png"), previous) << "a failed run touched its output";
  }
  EXPECT_TRUE(temp_files_in(dir).empty());
  return r;
}

}  // namespace rastray::test
