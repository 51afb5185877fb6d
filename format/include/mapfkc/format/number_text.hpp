// Numbers as text, read and written one way everywhere: every reader of a
// text format and every flag reads numbers through read_number and
// read_integer, every fixed-decimals figure is written by fixed_decimals and
// every figure with a count of significant digits by significant_digits
// (from base, which messages need). All are independent of the C locale (a Python host may
// set LC_NUMERIC) and give the same bytes on every machine (docs/formats.md,
// "Numbers in text").
#pragma once

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "mapfkc/base/significant_digits.hpp"

namespace mapfkc {

/// A decimal number: an optional '-', digits with an optional '.' and
/// fraction (at least one digit on one side of the point), an optional
/// exponent ('e' or 'E', an optional sign, digits). Nothing else: no '+'
/// in front, no spaces, no hexadecimal, no "inf" or "nan". nullopt for any
/// other text and for a value beyond a double's range.
std::optional<double> read_number(std::string_view text);

/// Why read_integer refused a text.
enum class IntegerError { none, not_an_integer, out_of_range };

/// A decimal integer of type T: an optional '-' (for a signed T only) and
/// digits, nothing else. nullopt with `error` (when given) saying whether
/// the text is no integer at all or one outside T's range.
template <typename T>
std::optional<T> read_integer(std::string_view text, IntegerError* error = nullptr) {
  static_assert(std::is_integral_v<T>);
  auto refuse = [&](IntegerError why) -> std::optional<T> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  if (error != nullptr) *error = IntegerError::none;
  const std::string_view digits = !text.empty() && text.front() == '-' ? text.substr(1) : text;
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos)
    return refuse(IntegerError::not_an_integer);
  if (std::is_unsigned_v<T> && digits.size() != text.size())
    return refuse(IntegerError::not_an_integer);  // no sign for an unsigned type
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) return refuse(IntegerError::out_of_range);
  if (ec != std::errc() || end != text.data() + text.size())
    return refuse(IntegerError::not_an_integer);
  return value;
}

/// `value` with `decimals` digits after the point ("2.500"): a value that
/// rounds to zero has no sign ("0.000", never "-0.000"); magnitudes of
/// 1e15 and more, infinities and NaN in exponent form ("1.000e+15", "inf"),
/// never hundreds of digits.
std::string fixed_decimals(double value, int decimals);

}  // namespace mapfkc
