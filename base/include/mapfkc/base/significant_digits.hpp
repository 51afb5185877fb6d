// The one writer of numbers with a count of significant digits (messages,
// video and chart labels, options echoed in a plan): the same bytes in any
// locale (a Python host may set LC_NUMERIC) and on every machine. It lives
// in base because messages need it; format/number_text.hpp, the kit of
// numbers in text, offers it beside fixed_decimals.
#pragma once

#include <string>

namespace mapfkc {

/// `value` as printf's "%.*g" writes it in the C locale, with at most
/// `digits` significant digits ("2.5", "0.0001", "1e-05", "1e+300", "inf"),
/// except that a zero has no sign ("0", never "-0").
std::string significant_digits(double value, int digits);

}  // namespace mapfkc
