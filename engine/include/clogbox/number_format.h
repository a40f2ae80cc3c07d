// Numbers as text for files and messages: the shortest text that reads back to exactly the same
// value (std::to_chars), whatever the locale. The journal, the CSVs, the VTK files and messages
// write numbers this way, so a value read back from any of them is the value that was written.
#pragma once

#include <charconv>
#include <string>
#include <type_traits>

namespace clogbox {

// Appends `value`: a double as the shortest text that reads back as that double ("0.1", "2.5",
// "1e-300", "-0"), a float as the shortest that reads back as that float ("0.1" for 0.1f, not
// 0.10000000149011612), an integer in decimal. For writers of many numbers (VTK arrays): no string
// per number.
template <typename Number>
void append_number(std::string& out, Number value) {
  static_assert(std::is_arithmetic_v<Number> && !std::is_same_v<Number, bool>,
                "append_number writes numbers");
  char buffer[64];  // the longest double is 24 characters, the longest integer 20
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.append(buffer, end);
}

// The shortest text that reads back as exactly `v` ("0.1", "2", "1e-300").
std::string format_double(double v);

}  // namespace clogbox
