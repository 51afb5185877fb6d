// Typed, path-tracking access to a parsed JSON document: every failure is an
// InputError naming the file and the JSON pointer of the offending value
// (e.g. "plan.json: /agents/3/states/7/0: expected a finite number").
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace mapfkc {

using Json = nlohmann::ordered_json;

/// Parses JSON text; syntax errors become InputError with line and column,
/// and so do the checks of json_stream.hpp (depth, duplicate keys, trailing bytes).
Json parse_json_text(std::string_view text, const std::string& file);

/// A key as a JSON pointer token ("~" → "~0", "/" → "~1").
std::string escape_pointer_token(std::string_view key);
/// "null", "a boolean", "a number", "a string", "an array" or "an object".
std::string json_type_name(const Json& value);

class JsonCursor {
 public:
  JsonCursor(const Json& value, const std::string& file, std::string pointer = "")
      : value_(&value), file_(&file), pointer_(std::move(pointer)) {}

  const Json& value() const { return *value_; }
  const std::string& file() const { return *file_; }
  const std::string& pointer() const { return pointer_; }

  /// A required member of an object.
  JsonCursor operator[](std::string_view key) const;
  /// A member that may be absent (nullopt); a present null is returned as is.
  std::optional<JsonCursor> find(std::string_view key) const;
  /// An element of an array.
  JsonCursor operator[](std::size_t index) const;

  void expect_object() const;
  /// The size of an array, which must have at least `min_size` elements.
  std::size_t array_size(std::size_t min_size = 0) const;
  bool is_null() const { return value_->is_null(); }

  double number() const;  // finite
  double positive_number() const;
  std::optional<double> positive_number_or_null() const;
  int integer() const;  // an integral value in int range
  std::string string() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const Json* value_;
  const std::string* file_;
  std::string pointer_;
};

/// Checks `"format"` and `"version"` of a document.
void expect_format(const JsonCursor& root, std::string_view format, int version);

/// Appends a finite number as nlohmann's dump() writes it: the shortest
/// digits that read back to the same double, ".0" on whole numbers.
void append_json_double(double x, std::string& out);

/// Deterministic text of a document: short values on one line, longer ones
/// broken one member or element per line (a plan's states one per line).
std::string format_json_document(const Json& document);

}  // namespace mapfkc
