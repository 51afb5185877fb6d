// The message text every part's errors share (base/message_text.hpp,
// base/input_error.hpp): echoed input escaped, bounded, on one line.
#include <doctest/doctest.h>

#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"

using namespace mapfkc;

TEST_CASE("echoed input is escaped and bounded") {
  CHECK(printable("plain") == "plain");
  CHECK(printable(std::string("a\0b\x1b[31m\a", 9)) == "a\\x00b\\x1b[31m\\x07");
  CHECK(printable("caf\xc3\xa9 \xff") == "caf\xc3\xa9 \\xff");
  const std::string cut = printable(std::string(10000, 'x'), 50);
  CHECK(cut == std::string(50, 'x') + "…");
  CHECK(is_valid_utf8("caf\xc3\xa9"));
  CHECK_FALSE(is_valid_utf8("\xc3("));
}

TEST_CASE("an InputError message is one bounded line without raw control bytes") {
  const InputError e(std::string("ma\np\x1b.map"), "line 1, column 1",
                     "found '" + std::string(20 << 20, '\a') + "'");
  const std::string what = e.what();
  CHECK(what.size() < 2000);
  CHECK(what.find('\n') == std::string::npos);
  CHECK(what.find('\a') == std::string::npos);
  CHECK(what.find('\x1b') == std::string::npos);
  CHECK(what.find("…") != std::string::npos);
}
