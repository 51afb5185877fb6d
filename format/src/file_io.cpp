#include "mapfkc/format/file_io.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/limits.hpp"

namespace mapfkc {
namespace fs = std::filesystem;

std::string read_text_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path.string(), "", "cannot read file");
  if (static_cast<std::size_t>(size) > limits::kMaxFileBytes) {
    throw InputError(path.string(), "", "file is larger than the limit of 2 GiB");
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  in.read(text.data(), size);
  if (!in) throw InputError(path.string(), "", "cannot read file");
  return text;
}

namespace {

fs::path temporary_beside(const fs::path& target) {
  // Unique per process and per call; the leading dot keeps it out of globs.
  static std::atomic<unsigned> counter{0};
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++) + target.extension().string();
  return folder / name;
}

}  // namespace

void check_output_path(const fs::path& target) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw InputError(target.string(), "",
                     "cannot write: folder '" + folder.string() + "' does not exist");
  }
  if (fs::is_directory(target, ec))
    throw InputError(target.string(), "", "cannot write: is a directory");
  if (::access(folder.c_str(), W_OK) != 0) {
    throw InputError(target.string(), "",
                     "cannot write: folder '" + folder.string() + "' is not writable");
  }
}

TemporaryOutput::TemporaryOutput(const fs::path& target) : target_(target) {
  check_output_path(target);
  temporary_ = temporary_beside(target);
}

TemporaryOutput::~TemporaryOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void TemporaryOutput::commit() {
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) throw InputError(target_.string(), "", "cannot write: " + ec.message());
  committed_ = true;
}

void write_text_file_atomic(const fs::path& path, std::string_view text) {
  TemporaryOutput out(path);
  {
    std::ofstream file(out.path(), std::ios::binary | std::ios::trunc);
    if (!file)
      throw InputError(path.string(), "", "cannot write: cannot create a file in its folder");
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.flush();
    if (!file) throw InputError(path.string(), "", "cannot write: write failed");
  }
  out.commit();
}

}  // namespace mapfkc
