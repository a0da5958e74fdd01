// Warnings an input can repeat without bound (a missing library per mtllib, a missing texture per
// material, an unknown field per object): the first few are said, the rest counted in one line, so
// 10 000 missing libraries give 4 lines, not 10 000.
#pragma once
#include <string>
#include <vector>

namespace rastray {

inline constexpr size_t kShownRepeats = 3;  // of one kind of warning
inline constexpr size_t kMaxWarnings = 20;  // of all kinds together, from one scene

// One kind of warning: keeps the first kShownRepeats messages and counts the rest.
class RepeatedWarning {
 public:
  explicit RepeatedWarning(std::string kind) : kind_(std::move(kind)) {}  // e.g. "missing material libraries"
  void add(std::string message);
  // Appends the kept messages and, when there were more, "WHERE: and 9990 more KIND".
  void flush_into(std::vector<std::string>& warnings, const std::string& where) const;

 private:
  std::string kind_;
  std::vector<std::string> shown_;
  size_t count_ = 0;
};

// Keeps the first kMaxWarnings - 1 warnings and replaces the rest by one "and N more warnings" line.
void limit_warnings(std::vector<std::string>& warnings, const std::string& where);

}  // namespace rastray
