#include "common/util/warnings.h"

namespace rastray {

void RepeatedWarning::add(std::string message) {
  if (count_++ < kShownRepeats) shown_.push_back(std::move(message));
}

void RepeatedWarning::flush_into(std::vector<std::string>& warnings, const std::string& where) const {
  warnings.insert(warnings.end(), shown_.begin(), shown_.end());
  if (count_ > shown_.size())
    warnings.push_back(where + ": and " + std::to_string(count_ - shown_.size()) + " more " + kind_);
}

void limit_warnings(std::vector<std::string>& warnings, const std::string& where) {
  if (warnings.size() <= kMaxWarnings) return;
  size_t more = warnings.size() - (kMaxWarnings - 1);
  warnings.resize(kMaxWarnings - 1);
  warnings.push_back(where + ": and " + std::to_string(more) + " more warnings");
}

}  // namespace rastray
