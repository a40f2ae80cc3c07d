// Small text pieces the figure builders share.
#include <algorithm>

#include "clogbox/render/figures.h"

namespace clogbox::render {

std::string count_range_text(const std::vector<int64_t>& counts) {
  if (counts.empty()) return "0";
  const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
  if (*lo == *hi) return std::to_string(*lo);
  return std::to_string(*lo) + "–" + std::to_string(*hi);
}

std::string avalanche_count_text(const std::vector<int64_t>& counts) {
  const std::string n = count_range_text(counts);
  return n + (n == "1" ? " avalanche" : " avalanches");
}

std::string subscript_number(int n) {
  static const char* const kDigits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out = n < 0 ? "₋" : "";
  for (char c : std::to_string(n < 0 ? -static_cast<long long>(n) : n)) out += kDigits[c - '0'];
  return out;
}

}  // namespace clogbox::render
