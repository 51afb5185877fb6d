// The one reader and the one fixed-decimals writer of numbers in text
// (format/number_text.hpp): what they accept and write, in any locale.
#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mapfkc/format/number_text.hpp"

using mapfkc::fixed_decimals;
using mapfkc::IntegerError;
using mapfkc::read_integer;
using mapfkc::read_number;

TEST_CASE("read_number takes decimal numbers and nothing else") {
  CHECK(read_number("2") == 2.0);
  CHECK(read_number("-0.25") == -0.25);
  CHECK(read_number("1e-3") == 1e-3);
  CHECK(read_number("1.5E+2") == 150.0);
  CHECK(read_number(".5") == 0.5);
  CHECK(read_number("5.") == 5.0);
  CHECK(read_number("0.1") == 0.1);  // correctly rounded, as JSON's reader
  for (const char* refused :
       {"", "-", ".", "+1", " 1", "1 ", "0x10", "0x0.1p0", "inf", "-inf", "nan", "infinity", "1e",
        "1e+", "1,5", "1.2.3", "--1", "1e400", "١"}) {
    INFO(refused);
    CHECK_FALSE(read_number(refused).has_value());
  }
}

TEST_CASE("read_integer tells a text that is no integer from one out of range") {
  IntegerError error = IntegerError::none;
  CHECK(read_integer<int>("-17") == -17);
  CHECK(read_integer<std::uint64_t>("18446744073709551615", &error) ==
        std::numeric_limits<std::uint64_t>::max());
  CHECK(error == IntegerError::none);
  CHECK_FALSE(read_integer<std::uint64_t>("18446744073709551616", &error));
  CHECK(error == IntegerError::out_of_range);
  CHECK_FALSE(read_integer<int>("1099511627776", &error));
  CHECK(error == IntegerError::out_of_range);
  for (const char* refused : {"", "-", "+3", "3.0", "1e3", " 3", "3 ", "0x3", "three"}) {
    INFO(refused);
    CHECK_FALSE(read_integer<int>(refused, &error));
    CHECK(error == IntegerError::not_an_integer);
  }
  CHECK_FALSE(read_integer<unsigned>("-0", &error));  // no sign for an unsigned type
  CHECK(error == IntegerError::not_an_integer);
}

TEST_CASE("fixed_decimals writes one form of each value, without -0") {
  CHECK(fixed_decimals(2.5, 3) == "2.500");
  CHECK(fixed_decimals(1.23456, 3) == "1.235");
  CHECK(fixed_decimals(-1.5, 1) == "-1.5");
  CHECK(fixed_decimals(-0.0, 3) == "0.000");
  CHECK(fixed_decimals(-0.0004, 3) == "0.000");
  CHECK(fixed_decimals(-0.4, 0) == "0");
  CHECK(fixed_decimals(0.125, 2) == "0.12");  // round half to even, as printf
  CHECK(fixed_decimals(1e15, 3) == "1.000e+15");
  CHECK(fixed_decimals(-3e300, 2) == "-3.00e+300");
  CHECK(fixed_decimals(std::numeric_limits<double>::infinity(), 3) == "inf");
}

TEST_CASE("numbers read and written the same in a locale with a decimal comma") {
  // A Python host may set LC_NUMERIC; printf and strtod would follow it.
  const char* set = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
  if (set == nullptr) set = std::setlocale(LC_NUMERIC, "fr_FR.UTF-8");
  CHECK(read_number("2.5") == 2.5);
  CHECK_FALSE(read_number("2,5").has_value());
  CHECK(fixed_decimals(2.5, 2) == "2.50");
  std::setlocale(LC_NUMERIC, "C");
}
