#include "mapfkc/format/number_text.hpp"

#include <cmath>
#include <cstdlib>

namespace mapfkc {
namespace {

/// Whether `text` follows the grammar of read_number (from_chars alone would
/// also take "inf", "nan" and a leading '.' or '+' after the sign).
bool is_decimal_number(std::string_view text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && text[i] == '-') ++i;
  const std::size_t integer_begin = i;
  while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
  std::size_t digits = i - integer_begin;
  if (i < n && text[i] == '.') {
    ++i;
    const std::size_t fraction_begin = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    digits += i - fraction_begin;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t exponent_begin = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    if (i == exponent_begin) return false;
  }
  return i == n;
}

}  // namespace

std::optional<double> read_number(std::string_view text) {
  if (!is_decimal_number(text)) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string fixed_decimals(double value, int decimals) {
  char text[64];
  const bool huge = !(std::abs(value) < 1e15);  // NaN too
  const auto [end, ec] =
      std::to_chars(text, text + sizeof text, value,
                    huge ? std::chars_format::scientific : std::chars_format::fixed, decimals);
  std::string out = ec == std::errc() ? std::string(text, end) : std::string("nan");
  if (!huge && out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos)
    out.erase(0, 1);
  return out;
}

}  // namespace mapfkc
