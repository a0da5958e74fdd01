#include "common/util/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "common/util/errors.h"
#include "common/util/number_text.h"

namespace rastray {

namespace {

constexpr uint64_t kNoLimit = std::numeric_limits<uint64_t>::max();

// A cgroup's memory limit (v2 memory.max, v1 memory.limit_in_bytes), or kNoLimit when there is none ("max", or
// v1's "unlimited" of about 2^63) or the file is not there.
uint64_t cgroup_limit() {
  for (const char* file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(file);
    std::string text;
    if (!(in >> text)) continue;
    uint64_t value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && end == text.data() + text.size() && value > 0) return value;
  }
  return kNoLimit;
}

// The multiplier of a size suffix (k, m, g, t with an optional "b" or "ib"; any case), 0 when it is none of them.
uint64_t suffix_multiplier(std::string_view suffix) {
  std::string s;
  for (char c : suffix) s += char(std::tolower(static_cast<unsigned char>(c)));
  if (s.empty() || s == "b") return 1;
  static constexpr std::string_view kUnits = "kmgt";
  size_t unit = kUnits.find(s[0]);
  if (unit == std::string_view::npos || !(s.size() == 1 || s.substr(1) == "b" || s.substr(1) == "ib")) return 0;
  return 1ull << (10 * (unit + 1));
}

// The bytes `text` names, or a negative number when it is not a size.
double size_in_bytes(std::string_view text) {
  size_t digits = 0;
  while (digits < text.size() && (std::isdigit(static_cast<unsigned char>(text[digits])) || text[digits] == '.'))
    ++digits;
  std::string number(text.substr(0, digits));
  if (number.empty() || number.size() > 24 || number.front() == '.' || number.back() == '.' ||
      std::count(number.begin(), number.end(), '.') > 1)
    return -1;
  uint64_t multiplier = suffix_multiplier(text.substr(digits));
  if (multiplier == 0) return -1;
  double value = 0;
  auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc() || end != number.data() + number.size()) return -1;
  return value * double(multiplier);
}

}  // namespace

MemoryBudget MemoryBudget::of_this_machine() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  uint64_t most = pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : kNoLimit;
  most = std::min(most, cgroup_limit());
  rlimit address_space{};
  if (::getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY)
    most = std::min(most, uint64_t(address_space.rlim_cur));
  if (most == kNoLimit) return MemoryBudget();  // nothing says how much there is: no check
  return MemoryBudget(std::max(kMinMemoryBudget, most / 4 * 3));
}

MemoryBudget MemoryBudget::holding(uint64_t more) const {
  MemoryBudget b = *this;
  b.held_ = bytes_plus(held_, more);
  return b;
}

uint64_t MemoryBudget::left(uint64_t held) const {
  if (!limited()) return kNoLimit;
  const uint64_t in_use = bytes_plus(held_, held);
  return in_use >= bytes_ ? 0 : bytes_ - in_use;
}

bool MemoryBudget::allows(uint64_t need) const { return !limited() || bytes_plus(need, held_) <= bytes_; }

void MemoryBudget::check(uint64_t need, std::string_view who, std::string_view what, uint64_t held) const {
  held = bytes_plus(held, held_);
  const uint64_t total = bytes_plus(need, held);
  if (!limited() || total <= bytes_) return;
  // What the run holds already is said when it is more than a tenth of the total (else it changes nothing).
  std::string with =
      held > total / 10 ? " (" + memory_text(total) + " with the " + memory_text(held) + " the run holds already)" : "";
  throw InputError(std::string(who) + " needs about " + memory_text(need) + (what.empty() ? "" : " ") +
                   std::string(what) + with + ", over the memory budget of " + memory_text(bytes_) +
                   " (--memory-budget)");
}

std::string memory_budget_problem(std::string_view text) {
  if (text == "none") return "";
  const double bytes = size_in_bytes(text);
  if (bytes >= double(kMinMemoryBudget) && bytes <= double(kMaxMemoryBudget)) return "";
  const std::string expected =
      "expected a size from 1M to 1024T (bytes, or with K, M, G or T: powers of "
      "1024), e.g. 4G or 512M, or none, got ";
  return expected + shown_text(std::string(text));
}

MemoryBudget parse_memory_budget(std::string_view text, std::string_view option) {
  if (std::string problem = memory_budget_problem(text); !problem.empty())
    throw InputError(std::string(option) + ": " + problem);
  if (text == "none") return MemoryBudget();
  return MemoryBudget::of(uint64_t(size_in_bytes(text)));
}

std::string memory_text(uint64_t bytes) {
  char text[64];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%llu bytes", (unsigned long long)bytes);
    return text;
  }
  static constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = double(bytes) / 1024;
  int unit = 0;
  while (value >= 1024 && unit < 5) {
    value /= 1024;
    ++unit;
  }
  std::snprintf(text, sizeof text, "%.1f %s", value, kUnits[unit]);
  return text;
}

uint64_t bytes_times(uint64_t count, uint64_t each) {
  if (each != 0 && count > kNoLimit / each) return kNoLimit;
  return count * each;
}

uint64_t bytes_plus(uint64_t a, uint64_t b) { return a > kNoLimit - b ? kNoLimit : a + b; }

}  // namespace rastray
