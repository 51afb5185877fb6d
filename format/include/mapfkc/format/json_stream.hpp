// JSON read as a stream of events (nlohmann's SAX interface) from a file in
// chunks or from text, with the checks every mapfkc reader applies: nesting
// bounded (limits::kMaxJsonDepth), duplicate keys and bytes after the
// document refused, syntax errors located by line and column.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/format/json_cursor.hpp"

namespace mapfkc {

/// The bytes of a JSON document, from text or read from a file in chunks;
/// nlohmann's lexer reads them through iterator(). A NUL byte, which the
/// lexer would take for the end of the input, is handed on as U+0001 (which
/// it refuses) and remembered, so that the error can name it.
class JsonBytes {
 public:
  explicit JsonBytes(std::string_view text);
  /// Opens `path`: InputError if it is missing, a folder, not a regular
  /// file or larger than limits::kMaxFileBytes.
  JsonBytes(const std::filesystem::path& path, std::size_t chunk_bytes = std::size_t{1} << 20);
  /// A stream already open (tests and fuzzers: fmemopen); not closed here.
  JsonBytes(std::FILE* file, std::size_t chunk_bytes);
  ~JsonBytes();
  JsonBytes(const JsonBytes&) = delete;
  JsonBytes& operator=(const JsonBytes&) = delete;

  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = char;
    explicit iterator(JsonBytes* bytes) : bytes_(bytes) {}
    char operator*() const { return bytes_->current(); }
    iterator& operator++() {
      bytes_->advance();
      return *this;
    }
    bool operator==(const iterator& other) const {
      return (bytes_ == nullptr || bytes_->at_end()) ==
             (other.bytes_ == nullptr || other.bytes_->at_end());
    }
    bool operator!=(const iterator& other) const { return !(*this == other); }

   private:
    JsonBytes* bytes_;
  };
  iterator begin() { return iterator(this); }
  iterator end() { return iterator(nullptr); }

  /// "line L, column C" of a byte offset (reads the file again from the start).
  std::string location(std::size_t offset);
  /// Whether a NUL byte was met at or before `offset`.
  bool nul_before(std::size_t offset) const { return nul_seen_ && nul_offset_ <= offset; }

 private:
  char current() const {
    const char c = data_[pos_];
    return c == '\0' ? '\x01' : c;
  }
  // Here, not in the .cpp: the lexer calls it for every byte (as a call,
  // 5 % of the time a plan took to read).
  void advance() {
    if (data_[pos_] == '\0') [[unlikely]]
      note_nul();
    if (++pos_ == size_ && file_ != nullptr) [[unlikely]]
      refill();
  }
  void note_nul();
  bool at_end() const { return pos_ >= size_; }
  void refill();

  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  std::vector<char> buffer_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t pos_ = 0;
  std::size_t consumed_ = 0;  // bytes before data_
  bool nul_seen_ = false;
  std::size_t nul_offset_ = 0;
};

/// Parses a whole document with the checks above (the instance and report
/// readers). Errors are InputError naming `file`.
Json parse_json_checked(JsonBytes& bytes, const std::string& file);

}  // namespace mapfkc
