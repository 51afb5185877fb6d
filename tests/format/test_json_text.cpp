// The text mapfkc writes its documents in: byte for byte what nlohmann's
// dump() gives each value (format_json_document writes numbers and plain
// strings itself, for speed), so that plans written before and after stay
// identical (users' golden files).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "mapfkc/format/json_cursor.hpp"
#include "test_support.hpp"

using namespace mapfkc;

namespace {

std::string dumped(double x) { return Json(x).dump(); }

std::string appended(double x) {
  std::string out = "<";  // appends, never replaces
  append_json_double(x, out);
  return out.substr(1);
}

// How a value sits inside a document: the members of a flat object on one
// line, as dump() writes each.
std::string echoed(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

TEST_CASE("numbers are written with dump()'s digits") {
  SUBCASE("whole numbers, where the fast path writes them") {
    for (int i = -200000; i <= 200000; ++i) REQUIRE(appended(i) == dumped(i));
    for (double x = 1; x < 1e17; x *= 10) {
      for (const double y : {x - 1, x, x + 1, -x, 3 * x, std::nextafter(x, 0.0)}) {
        CAPTURE(y);
        REQUIRE(appended(y) == dumped(y));
      }
    }
    CHECK(appended(0.0) == "0.0");
    CHECK(appended(-0.0) == dumped(-0.0));
    CHECK(appended(270.0) == "270.0");
  }
  SUBCASE("fractions a plan holds: halves, quarters, tenths, times") {
    for (int i = -4000; i <= 4000; ++i) {
      for (const double y : {i / 2.0, i / 4.0, i / 10.0, i / 3.0, i * 0.1 + 0.05}) {
        CAPTURE(y);
        REQUIRE(appended(y) == dumped(y));
      }
    }
  }
  SUBCASE("any bit pattern of a finite double") {
    std::mt19937_64 random(25);
    for (int k = 0; k < 200000; ++k) {
      const std::uint64_t bits = random();
      double y;
      std::memcpy(&y, &bits, sizeof y);
      if (!std::isfinite(y)) continue;
      CAPTURE(y);
      REQUIRE(appended(y) == dumped(y));
    }
    for (const double y :
         {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
          std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::max(), 1e-5,
          1e-4, 123456789012345.6, 1e15 - 0.5}) {
      CAPTURE(y);
      CHECK(appended(y) == dumped(y));
    }
  }
}

TEST_CASE("a document's scalars and keys are written as dump() writes them") {
  const std::string quote = "say \"hi\"";
  const std::string control = std::string("tab\there, nul ") + '\0' + ", bell \x07";
  const std::string accents = "caf\xc3\xa9 \xe2\x86\x92";
  const std::string broken = "bad \xff\xfe byte";
  Json doc = {{"format", "x"}, {"flat", Json::object()}};
  Json& flat = doc["flat"];
  flat[quote] = quote;
  flat["back\\slash"] = control;
  flat[accents] = accents;
  flat["broken"] = broken;
  flat["numbers"] = Json::array({1, -2, std::uint64_t{18446744073709551615ULL}, 2.5, -0.0, true,
                                 false, nullptr, std::numeric_limits<double>::infinity()});
  // Members in the order they were made (Json is nlohmann's ordered_json).
  const auto inline_text = [](const Json& v) {
    if (!v.is_array()) return v.dump(-1, ' ', false, Json::error_handler_t::replace);
    std::string list;
    for (const Json& item : v) list += (list.empty() ? "" : ", ") + item.dump();
    return "[" + list + "]";
  };
  std::string members;
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    if (!members.empty()) members += ", ";
    members += echoed(it.key()) + ": " + inline_text(it.value());
  }
  const std::string expected = "{\n  \"format\": \"x\",\n  \"flat\": {" + members + "}\n}\n";
  CHECK(format_json_document(doc) == expected);
}

TEST_CASE("a list of strings stays on one line only while it fits") {
  Json doc = {{"rows", Json::array({std::string(50, '.'), std::string(50, '@')})}};
  const std::string wide = format_json_document(doc);
  CHECK(wide == "{\n  \"rows\": [\n    \"" + std::string(50, '.') + "\",\n    \"" +
                    std::string(50, '@') + "\"\n  ]\n}\n");
  doc["rows"] = Json::array({"....", "@@@@"});
  CHECK(format_json_document(doc) == "{\n  \"rows\": [\"....\", \"@@@@\"]\n}\n");
}
