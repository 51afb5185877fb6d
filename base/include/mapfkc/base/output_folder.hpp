// An output folder written whole or not at all: the files
// go into a temporary sibling folder, which then takes the target's place in
// one rename; on failure, or when SIGINT or SIGTERM stops the process, the
// temporary folder is removed and the target, if it existed, is left as it was.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string_view>

#include "mapfkc/base/file_io.hpp"

namespace mapfkc {

class TemporaryFolder {
 public:
  /// Checks that `target` can be replaced — missing, empty, or an earlier
  /// output holding only regular files and one of `signature` (e.g.
  /// index.html), so that no folder of other files is ever deleted — and
  /// creates the temporary sibling ".NAME.tmp-PID" (and missing parents).
  /// InputError naming `target` otherwise.
  TemporaryFolder(const std::filesystem::path& target,
                  std::initializer_list<std::string_view> signature);
  ~TemporaryFolder();  // not committed: removes what the constructor created
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  /// Puts the temporary folder in the target's place (an atomic exchange
  /// where the file system has one) and removes the old contents.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::filesystem::path created_parent_;  // the first parent folder created, or empty
  bool committed_ = false;
  std::optional<FolderRemovedOnSignal> removed_on_signal_;  // until committed
};

}  // namespace mapfkc
