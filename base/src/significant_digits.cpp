#include "mapfkc/base/significant_digits.hpp"

#include <charconv>
#include <system_error>

namespace mapfkc {

std::string significant_digits(double value, int digits) {
  if (value == 0.0) return "0";  // -0 too
  // to_chars with a precision is "%.*g" in the C locale, whatever the locale is.
  char text[128];
  const auto [end, ec] =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, digits);
  return ec == std::errc() ? std::string(text, end) : std::string("nan");
}

}  // namespace mapfkc
