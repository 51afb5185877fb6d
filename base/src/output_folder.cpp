#include "mapfkc/base/output_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "mapfkc/base/input_error.hpp"

namespace mapfkc {
namespace fs = std::filesystem;

namespace {

fs::path normal_target(const fs::path& target) {
  fs::path p = fs::absolute(target).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "out/"
  return p;
}

// What may be replaced: a missing or empty folder, or an earlier output of
// regular files holding one of `signature`.
void check_replaceable(const fs::path& target, std::initializer_list<std::string_view> signature) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return;
  // Replacing the folder one stands in would leave the shell in a deleted one.
  const fs::path here = fs::current_path(ec).lexically_normal();
  if (!ec && (here == target || here.string().starts_with(target.string() + "/")))
    throw InputError(target.string(), "",
                     "is the current folder or holds it; write the review from outside it");
  if (!fs::is_directory(status))
    throw InputError(target.string(), "", "exists and is not a folder");
  bool signed_by_us = false;
  bool empty = true;
  for (const fs::directory_entry& entry : fs::directory_iterator(target, ec)) {
    empty = false;
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) {
      throw InputError(target.string(), "",
                       "holds '" + name +
                           "', which is not a file an earlier review wrote; give a new or "
                           "empty folder");
    }
    for (const std::string_view s : signature) signed_by_us = signed_by_us || name == s;
  }
  if (ec) throw InputError(target.string(), "", "cannot list the folder: " + ec.message());
  if (!empty && !signed_by_us) {
    throw InputError(target.string(), "",
                     "is not empty and not an earlier review (no index.html); give a new or "
                     "empty folder");
  }
}

}  // namespace

TemporaryFolder::TemporaryFolder(const fs::path& target,
                                 std::initializer_list<std::string_view> signature)
    : target_(normal_target(target)) {
  check_replaceable(target_, signature);
  std::error_code ec;
  const fs::path parent = target_.parent_path();
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    created_parent_ = p;
  fs::create_directories(parent, ec);
  temporary_ = parent / ("." + target_.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(temporary_, ec);  // a leftover of a killed run with the same pid
  if (!fs::create_directory(temporary_, ec)) {
    if (!created_parent_.empty()) fs::remove_all(created_parent_, ec);
    throw InputError(
        target_.string(), "",
        "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
  }
  removed_on_signal_.emplace(temporary_);
}

TemporaryFolder::~TemporaryFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
  if (!created_parent_.empty()) fs::remove_all(created_parent_, ec);
}

void TemporaryFolder::commit() {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(temporary_, target_, ec);
    if (ec) throw InputError(target_.string(), "", "cannot create the folder: " + ec.message());
    committed_ = true;
    removed_on_signal_.reset();
    return;
  }
  // Both exist: swap them in one step, then remove the old contents, now at
  // the temporary path.
  if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    // No exchange on this file system: two renames, the old folder kept
    // until the new one is in place.
    const fs::path old = temporary_.string() + "-old";
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec) throw InputError(target_.string(), "", "cannot replace the folder: " + ec.message());
    fs::rename(temporary_, target_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, target_, back);
      throw InputError(target_.string(), "", "cannot replace the folder: " + ec.message());
    }
    fs::remove_all(old, ec);
    committed_ = true;
    removed_on_signal_.reset();
    return;
  }
  // From here the temporary path holds the old contents: a signal may
  // remove them too.
  committed_ = true;
  fs::remove_all(temporary_, ec);
  removed_on_signal_.reset();
}

}  // namespace mapfkc
