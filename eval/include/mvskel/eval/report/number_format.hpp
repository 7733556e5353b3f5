#pragma once
// Numbers as the reports print them.
#include <string>
#include <string_view>

namespace mvskel::eval::report {

// Fixed decimals for reports ("nan" never appears: undefined values give `undefined`).
std::string format_fixed(double value, int decimals, std::string_view undefined = "-");

}  // namespace mvskel::eval::report
