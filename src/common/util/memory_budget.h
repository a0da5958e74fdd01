// One memory budget per run: how many bytes a run's large allocations may hold at once, and the check each of
// them makes before it allocates. Each estimate is an upper bound of what it counts, from what is known first (a
// file's size and a scan of its text, an image header, an option and the scene's counts), so a run that would
// pass the budget stops with one line naming the file or the option, never at the allocator ("out of memory",
// or the kernel's OOM killer). The default is 3/4 of what this machine (or its cgroup, or RLIMIT_AS) allows;
// `--memory-budget SIZE` sets another, `none` turns the checks off (docs/robustness.md, "Limits").
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace rastray {

class MemoryBudget {
 public:
  // No budget: nothing is refused (what library callers and tests get unless they ask for one).
  MemoryBudget() = default;
  static MemoryBudget of(uint64_t bytes) { return MemoryBudget(bytes); }
  // 3/4 of the least of physical memory, the cgroup's memory limit and RLIMIT_AS: the quarter left is for the
  // system, the program itself and what the estimates leave out (libraries' own allocations, Mesa's).
  static MemoryBudget of_this_machine();

  bool limited() const { return bytes_ > 0; }
  uint64_t bytes() const { return bytes_; }  // 0: no budget
  // The same budget, with `more` bytes held by the caller (a parsed JSON document while the meshes it names are
  // read): a check further down counts them with its own.
  MemoryBudget holding(uint64_t more) const;
  uint64_t held() const { return held_; }
  // Bytes left when `held` more are in use (UINT64_MAX without a budget, 0 when over it): what a child process
  // reading one file may be given, as its RLIMIT_AS, on top of its own program's address space.
  uint64_t left(uint64_t held = 0) const;
  // Whether `need` more bytes fit, with what the budget holds already.
  bool allows(uint64_t need) const;

  // Refuses `need` more bytes on top of `held` when together they pass the budget. The message is one line,
  // "WHO needs about 12.0 GiB WHAT, over the memory budget of 4.0 GiB (--memory-budget)", with what is held
  // said when it counts: WHO names the file or the option, WHAT says for what ("of shadow maps", "to load").
  void check(uint64_t need, std::string_view who, std::string_view what, uint64_t held = 0) const;

  bool operator==(const MemoryBudget&) const = default;

 private:
  explicit MemoryBudget(uint64_t bytes) : bytes_(bytes) {}
  uint64_t bytes_ = 0;
  uint64_t held_ = 0;  // what the callers hold, counted by every check
};

// The smallest budget --memory-budget takes (below it the program itself does not fit) and the largest.
inline constexpr uint64_t kMinMemoryBudget = 1ull << 20;
inline constexpr uint64_t kMaxMemoryBudget = 1ull << 50;

// "" when `text` is a budget --memory-budget accepts, else what is wrong: a number of bytes with an optional
// binary suffix K, M, G or T (also KiB, MB, ...: every suffix counts in powers of 1024), e.g. 4G, 512M, 1.5G,
// from 1M to 1024T, or `none`.
std::string memory_budget_problem(std::string_view text);
// The budget `text` names (checked by memory_budget_problem first; throws InputError naming the option).
MemoryBudget parse_memory_budget(std::string_view text, std::string_view option = "--memory-budget");

// Bytes for messages, in powers of 1024: "512 bytes", "64.0 MiB", "12.0 GiB".
std::string memory_text(uint64_t bytes);
// count * each, saturating at UINT64_MAX: an estimate from a file's counts must not wrap around.
uint64_t bytes_times(uint64_t count, uint64_t each);
uint64_t bytes_plus(uint64_t a, uint64_t b);

}  // namespace rastray
