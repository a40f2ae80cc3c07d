// Numbers as text (clogbox/number_format.h).
#include "clogbox/number_format.h"

namespace clogbox {

std::string format_double(double v) {
  std::string out;
  append_number(out, v);
  return out;
}

}  // namespace clogbox
