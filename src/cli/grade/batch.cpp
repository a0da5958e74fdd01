#include "cli/grade/batch.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/grade/grade_folder.h"
#include "cli/output_dir.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"

extern char** environ;

namespace rastray::cli::grade {

namespace {

namespace fs = std::filesystem;

// "K/N" with 1 <= K <= N.
std::pair<int, int> parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n)
    throw InputError("--shard " + text + ": expected K/N with 1 <= K <= N, e.g. 3/10");
  return {k, n};
}

// A submission's result folder name: its own folder's name (two with one name: an error, said before grading).
std::vector<std::pair<fs::path, std::string>> named_submissions(std::vector<std::string> subs) {
  std::sort(subs.begin(), subs.end());
  std::vector<std::pair<fs::path, std::string>> out;
  std::map<std::string, std::string> seen;
  std::error_code ec;
  for (const std::string& s : subs) {
    const fs::path p(s);
    if (!fs::is_directory(p, ec)) continue;  // a stray file in DIR/*: not a submission
    std::string name = p.lexically_normal().filename().string();
    if (name.empty()) name = p.lexically_normal().parent_path().filename().string();
    if (auto [it, fresh] = seen.emplace(name, s); !fresh)
      throw InputError("--submissions: " + it->second + " and " + s + " have one name; their results would collide");
    out.push_back({p, name});
  }
  if (out.empty()) throw InputError("--submissions: expected student folders, none of the paths given is one");
  return out;
}

struct Child {
  pid_t pid = -1;
  size_t index = 0;
  fs::path errors;
};

Child start(const std::vector<std::string>& argv, size_t index, const fs::path& errors) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> copy = argv;
  std::vector<char*> p;
  for (std::string& s : copy) p.push_back(s.data());
  p.push_back(nullptr);
  Child c{-1, index, errors};
  const int status = ::posix_spawn(&c.pid, "/proc/self/exe", &actions, nullptr, p.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) throw std::runtime_error("cannot start rastray for a submission");
  return c;
}

std::string first_line_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line.rfind("rastray: ", 0) == 0 ? line.substr(9) : line;
}

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  for (size_t at = s.find('"'); at != std::string::npos; at = s.find('"', at + 2)) s.insert(at, "\"");
  return "\"" + s + "\"";
}

std::string csv_row(const std::string& name, const nlohmann::json& g) {
  auto num = [&](const char* key) { return g.contains(key) && !g[key].is_null() ? g[key].dump() : std::string(); };
  char score[32];
  std::snprintf(score, sizeof score, "%.2f", g.value("score", 0.0));
  const std::string status = g.contains("failed") ? "failed" : g.value("passed", false) ? "pass" : "fail";
  const std::string cause =
      g.contains("main_cause") && g["main_cause"].is_string() ? g["main_cause"].get<std::string>() : "";
  return csv_field(name) + "," + status + "," + score + "," + num("wrong") + "," + num("pixels") + "," + cause + "," +
         num("unexplained") + "," + csv_field(g.value("failed", std::string())) + "\n";
}

constexpr const char* kCsvHeader = "submission,status,score,wrong_pixels,pixels,main_cause,unexplained,failure\n";

void draw_progress(size_t done, size_t total) {
  if (!isatty(STDERR_FILENO)) return;
  const int width = 40, filled = int(width * done / std::max<size_t>(total, 1));
  std::cerr << "\r[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), ' ') << "] " << done
            << "/" << total << (done == total ? "\n" : "") << std::flush;
}

}  // namespace

int grade_batch(const BatchSettings& b) {
  auto subs = named_submissions(b.submissions);
  std::string csv_name = "grades.csv";
  if (!b.shard.empty()) {
    const auto [k, n] = parse_shard(b.shard);
    std::vector<std::pair<fs::path, std::string>> mine;
    for (size_t i = size_t(k - 1); i < subs.size(); i += size_t(n)) mine.push_back(subs[i]);
    subs = mine;
    csv_name = "grades-" + std::to_string(k) + "-of-" + std::to_string(n) + ".csv";
  }
  const fs::path root(b.root);
  check_output_dir(root);
  std::error_code ec;
  fs::create_directory(root, ec);
  const int jobs = b.jobs > 0 ? b.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Child> running;
  std::vector<int> status(subs.size(), 2);
  std::vector<std::string> error_line(subs.size());
  size_t next = 0, done = 0;
  draw_progress(0, subs.size());
  while (done < subs.size()) {
    while (next < subs.size() && int(running.size()) < jobs) {
      std::vector<std::string> argv{
          "rastray",   "grade", b.scene, subs[next].first.string(), "--out", (root / subs[next].second).string(),
          "--threads", "1"};
      if (!b.run.empty()) argv.insert(argv.end(), {"--run", b.run});
      argv.insert(argv.end(), b.pass_on.begin(), b.pass_on.end());
      running.push_back(start(argv, next, root / (".rastray-batch-" + std::to_string(next) + ".err")));
      ++next;
    }
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid < 0) continue;
    auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    status[it->index] = WIFEXITED(st) ? WEXITSTATUS(st) : 3;
    if (status[it->index] > 1) {
      error_line[it->index] = first_line_of(it->errors);
      if (error_line[it->index].empty()) error_line[it->index] = "the grading process ended with no message";
    }
    fs::remove(it->errors, ec);
    running.erase(it);
    draw_progress(++done, subs.size());
  }
  // A submission its grader refused (bad outputs without --run, or a grader that died): a result folder anyway.
  std::string csv = kCsvHeader;
  bool all_passed = true;
  for (size_t i = 0; i < subs.size(); ++i) {
    const fs::path out = root / subs[i].second;
    if (status[i] > 1) write_failed_grade(b.scene, subs[i].first.string(), out, error_line[i]);
    std::ifstream in(out / "grade.json");
    nlohmann::json g = nlohmann::json::parse(in, nullptr, false);
    if (g.is_discarded()) g = {{"failed", "no grade.json"}, {"score", 0}};
    csv += csv_row(subs[i].second, g);
    all_passed = all_passed && status[i] == 0;
    const std::string why = g.contains("failed") ? ", " + g.value("failed", std::string()) : "";
    std::cout << subs[i].second << ": " << (status[i] == 0 ? "pass" : "fail") << why << "\n";
  }
  OutputSet set;
  set.add(root / csv_name, csv);
  set.commit();
  std::cout << "graded " << subs.size() << " submissions into " << b.root << ", " << csv_name << "\n";
  return all_passed ? 0 : 1;
}

int merge_results(const std::string& root_text) {
  const fs::path root(root_text);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError("--merge " + root_text + ": expected the result folders' root");
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec))
    if (e.is_directory(ec) && fs::is_regular_file(e.path() / "grade.json", ec)) names.push_back(e.path().filename());
  if (names.empty()) throw InputError("--merge " + root_text + ": no result folder (NAME/grade.json) in it");
  std::sort(names.begin(), names.end());
  std::string csv = kCsvHeader;
  for (const std::string& name : names) {
    std::ifstream in(root / name / "grade.json");
    nlohmann::json g = nlohmann::json::parse(in, nullptr, false);
    if (g.is_discarded() || !g.is_object()) throw InputError((root / name / "grade.json").string() + ": not JSON");
    csv += csv_row(name, g);
  }
  OutputSet set;
  set.add(root / "grades.csv", csv);
  set.commit();
  std::cout << "merged " << names.size() << " result folders into " << (root / "grades.csv").string() << "\n";
  return 0;
}

}  // namespace rastray::cli::grade
