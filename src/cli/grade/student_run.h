// `rastray grade --run CMD`: the student's program run on the export, in the sandbox rastray runs its own
// parsers in (common/util/sandboxed_child.h): rastray-import applies a memory limit, a CPU-time limit and a cap
// on every file's size, then execs the program in a fresh scratch folder; rastray kills it after the wall-clock
// limit. What went wrong is said in one line: a crash (the signal), a timeout, an exit status, the memory limit.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/util/sandboxed_child.h"

namespace rastray::cli::grade {

struct StudentLimits {
  ChildLimits child{uint64_t(2) << 30, 60, 60};  // 2 GiB, 60 s of CPU time, 60 s of wall-clock time
  uint64_t file_bytes = uint64_t(256) << 20;  // each file it writes: a 4K frame's PFM is 100 MB
};

// CMD split into words as a shell splits them (single and double quotes, backslash), without running a shell;
// {scene}, {out} and {dir} replaced by the export folder, the output folder and the submission's folder. A
// relative path that exists is made absolute (the program runs in its scratch folder). Throws InputError.
std::vector<std::string> student_command(const std::string& cmd, const std::filesystem::path& scene,
                                         const std::filesystem::path& out, const std::filesystem::path& dir);

// Runs the command; nothing when it exited with status 0, else why not ("crashed: killed by signal 11
// (SIGSEGV)", "timed out: took more than 60 s"), with the last line of what it wrote to standard error.
std::optional<std::string> run_student(const std::vector<std::string>& command, const StudentLimits& limits);

}  // namespace rastray::cli::grade
