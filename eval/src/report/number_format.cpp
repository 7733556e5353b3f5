#include "mvskel/eval/report/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace mvskel::eval::report {

std::string format_fixed(double x, int decimals, std::string_view undefined) {
  if (!std::isfinite(x)) return std::string(undefined);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  // "-0.0" reads as a sign where there is none.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace mvskel::eval::report
