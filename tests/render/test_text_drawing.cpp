#include "test_support.hpp"
#include "text_drawing.hpp"

using namespace mapfkc::render;

TEST_CASE("numbers are written short") {
  CHECK(short_number(2.0) == "2");
  CHECK(short_number(2.5) == "2.5");
  CHECK(short_number(0.25) == "0.25");
  CHECK(short_number(100.0) == "100");
  CHECK(short_number(0.0) == "0");
  CHECK(short_number(0.0015) == "0.0015");
}

TEST_CASE("text is sized by the height of its digits") {
  for (double height : {8.0, 14.0, 30.0}) {
    const int measured = text_size("0123", text_style(height)).height;
    CHECK(std::abs(measured - height) <= 1.5);
  }
  CHECK(text_size("00", text_style(14)).width > text_size("0", text_style(14)).width);
}
