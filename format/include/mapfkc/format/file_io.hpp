// Whole-file reads with a size bound, and writes that never leave a
// half-written file: content goes to a temporary file in the target folder
// and is renamed over the target only when complete.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace mapfkc {

/// Reads a file whole; InputError if it is missing, unreadable or too large.
std::string read_text_file(const std::filesystem::path& path);

/// InputError unless a file can be created at `target` (its folder exists
/// and is writable, and it is not a folder): long jobs check this first.
void check_output_path(const std::filesystem::path& target);

/// Writes text atomically; InputError if the target folder cannot be written.
void write_text_file_atomic(const std::filesystem::path& path, std::string_view text);

/// A temporary file beside `target` for writers that need a path (videos,
/// images). commit() renames it over the target; otherwise the destructor
/// removes it, so a failure leaves nothing at the target.
class TemporaryOutput {
 public:
  explicit TemporaryOutput(const std::filesystem::path& target);
  ~TemporaryOutput();
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;

  /// The temporary path; it keeps the target's extension so that encoders
  /// choosing a container by extension pick the right one.
  const std::filesystem::path& path() const { return temporary_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

}  // namespace mapfkc
