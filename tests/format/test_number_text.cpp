// The one reader and the writers of numbers in text (format/number_text.hpp:
// fixed decimals, significant digits): what they accept and write, in any
// locale.
#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/number_text.hpp"

using mapfkc::fixed_decimals;
using mapfkc::IntegerError;
using mapfkc::read_integer;
using mapfkc::read_number;
using mapfkc::significant_digits;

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

TEST_CASE("significant_digits writes what %g writes in the C locale, without -0") {
  CHECK(significant_digits(2.5, 6) == "2.5");
  CHECK(significant_digits(0.1234567, 6) == "0.123457");
  CHECK(significant_digits(0.1234567, 10) == "0.1234567");
  CHECK(significant_digits(1e-5, 6) == "1e-05");
  CHECK(significant_digits(123456789.0, 3) == "1.23e+08");
  CHECK(significant_digits(-3e300, 6) == "-3e+300");
  CHECK(significant_digits(0.125, 2) == "0.12");  // round half to even, as printf
  CHECK(significant_digits(9.9999999, 6) == "10");
  CHECK(significant_digits(-0.0, 6) == "0");  // printf writes "-0"
  CHECK(significant_digits(std::numeric_limits<double>::infinity(), 6) == "inf");
  CHECK(significant_digits(-std::numeric_limits<double>::infinity(), 6) == "-inf");
  // Byte for byte what printf writes (outputs stay as they were), over
  // magnitudes, signs and the digit counts in use.
  for (const int digits : {1, 3, 6, 10, 17}) {
    for (double v = 1.0 / 3.0e12; v < 1e18; v *= 7.3) {
      for (const double x : {v, -v, v * (1.0 + 1e-9)}) {
        char expected[64];
        std::snprintf(expected, sizeof expected, "%.*g", digits, x);
        INFO(expected);
        CHECK(significant_digits(x, digits) == expected);
      }
    }
  }
}

TEST_CASE("numbers read and written the same in a locale with a decimal comma") {
  // A Python host may set LC_NUMERIC; printf and strtod would follow it.
  // Debian's minimal images have no such locale (`locale -a`: C, POSIX);
  // `localedef -i de_DE -f UTF-8 DIR/de_DE.UTF-8` and LOCPATH=DIR give one.
  const char* set = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
  if (set == nullptr) set = std::setlocale(LC_NUMERIC, "fr_FR.UTF-8");
  if (set == nullptr) MESSAGE("no locale with a decimal comma here: checked in the C locale only");
  char printed[16];
  std::snprintf(printed, sizeof printed, "%.1f", 2.5);
  if (set != nullptr) CHECK(std::string(printed) == "2,5");  // the locale is in effect
  CHECK(read_number("2.5") == 2.5);
  CHECK_FALSE(read_number("2,5").has_value());
  CHECK(fixed_decimals(2.5, 2) == "2.50");
  CHECK(fixed_decimals(-0.0001, 3) == "0.000");
  CHECK(significant_digits(2.5, 6) == "2.5");
  CHECK(significant_digits(1234567.0, 3) == "1.23e+06");
  CHECK(mapfkc::message_number(0.25) == "0.25");
  std::setlocale(LC_NUMERIC, "C");
}
