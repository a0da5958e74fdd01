#include "cli/grade/student_run.h"

#include <csignal>

#include "common/util/errors.h"
#include "common/util/input_file.h"

namespace rastray::cli::grade {

namespace {

std::vector<std::string> split_words(const std::string& cmd) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < cmd.size(); ++i) {
    const char c = cmd[i];
    if (quote) {
      if (c == quote)
        quote = 0;
      else if (c == '\\' && quote == '"' && i + 1 < cmd.size())
        word += cmd[++i];
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c, in_word = true;
    } else if (c == '\\' && i + 1 < cmd.size()) {
      word += cmd[++i], in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear(), in_word = false;
    } else {
      word += c, in_word = true;
    }
  }
  if (quote) throw InputError(std::string("--run: the quote ") + quote + " is not closed");
  if (in_word) words.push_back(word);
  return words;
}

void replace_all(std::string& s, const std::string& key, const std::string& value) {
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
}

// The last line it wrote to standard error (of the first 8 KiB): Python's exception, C++'s terminate message.
std::string last_line(const std::string& text) {
  const size_t end = text.find_last_not_of(" \n\t\r");
  if (end == std::string::npos) return "";
  const size_t start = text.rfind('\n', end);
  std::string line =
      text.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
  return line.size() > 200 ? line.substr(0, 200) + "..." : line;
}

}  // namespace

std::vector<std::string> student_command(const std::string& cmd, const std::filesystem::path& scene,
                                         const std::filesystem::path& out, const std::filesystem::path& dir) {
  std::vector<std::string> words = split_words(cmd);
  if (words.empty()) throw InputError("--run: expected a command, e.g. \"python3 student.py {scene} {out}\"");
  if (cmd.find("{out}") == std::string::npos)
    throw InputError("--run: the command never names {out}, the folder its program must write into");
  std::error_code ec;
  for (std::string& w : words) {
    const bool placeholder = w.find('{') != std::string::npos;
    replace_all(w, "{scene}", std::filesystem::absolute(scene).string());
    replace_all(w, "{out}", std::filesystem::absolute(out).string());
    replace_all(w, "{dir}", std::filesystem::absolute(dir).string());
    const std::filesystem::path p(w);
    if (!placeholder && p.is_relative() && w.find('/') != std::string::npos && std::filesystem::exists(p, ec))
      w = std::filesystem::absolute(p).string();
    else if (!placeholder && &w != &words.front() && p.is_relative() && std::filesystem::is_regular_file(p, ec))
      w = std::filesystem::absolute(p).string();  // a script named bare, beside the instructor
  }
  return words;
}

std::optional<std::string> run_student(const std::vector<std::string>& command, const StudentLimits& limits) {
  std::vector<std::string> args{"run", std::to_string(limits.file_bytes)};
  args.insert(args.end(), command.begin(), command.end());
  const ChildRun run = run_sandboxed(importer_executable(), args, limits.child, 1 << 20);
  const std::string err = last_line(run.errors), said = err.empty() ? "" : " (it said: " + err + ")";
  switch (run.end) {
    case ChildRun::End::Exited:
      if (run.exit_code == 0) return std::nullopt;
      if (run.exit_code == 127 && err.rfind("cannot start", 0) == 0) return "could not start: " + err;
      return "failed: exited with status " + std::to_string(run.exit_code) + said;
    case ChildRun::End::TimedOut:
      return "timed out: " + child_failure(run, limits.child);
    case ChildRun::End::Signalled:
      if (run.signal == SIGXFSZ) return "wrote a file larger than " + byte_size_text(limits.file_bytes) + said;
      if (run.signal == SIGXCPU) return "timed out: " + child_failure(run, limits.child);
      return "crashed: " + child_failure(run, limits.child) + said;
    case ChildRun::End::ReplyTooLarge:
      return "failed: " + child_failure(run, limits.child);
  }
  return "failed";
}

}  // namespace rastray::cli::grade
