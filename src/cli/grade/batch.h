// A course's worth of submissions (docs/grading.md, "A course"): each submission graded by its own rastray
// process (`rastray grade SCENE SUB --out ROOT/NAME`, several at once), so a submission that breaks anything
// breaks only its own process; one result folder each and ROOT/grades.csv. --shard K/N takes every N-th
// submission of the sorted list, so shards on machines with no coordinator split a course between them; each
// writes grades-K-of-N.csv and `--merge ROOT` rebuilds grades.csv from every result folder's grade.json.
#pragma once
#include <string>
#include <vector>

namespace rastray::cli::grade {

struct BatchSettings {
  std::string scene;
  std::vector<std::string> submissions;  // folders
  std::string root;  // the result folders' parent
  std::string run;  // --run CMD, or empty
  std::string shard;  // "K/N", or empty
  int jobs = 0;  // processes at once; 0: one per core
  std::vector<std::string> pass_on;  // options every child gets (--loop any, ...)
};

// Grades the submissions; 0 when every one passed, 1 otherwise; 2 (InputError) for bad arguments.
int grade_batch(const BatchSettings& settings);
// ROOT/grades.csv from ROOT/*/grade.json; 0, or InputError when ROOT holds no result folder.
int merge_results(const std::string& root);

}  // namespace rastray::cli::grade
