// Helpers shared by the tests: fixture paths, scratch folders, and a check
// that an InputError names the expected place.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include "mapfkc/format/input_error.hpp"

namespace mapfkc::test {

inline std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(MAPFKC_TEST_DATA) / name;
}
inline std::filesystem::path samples(const std::string& name) {
  return std::filesystem::path(MAPFKC_SAMPLES) / name;
}

/// A fresh folder under the system temp dir, removed at scope exit.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline ScratchDir::ScratchDir() {
  static int counter = 0;
  path_ = std::filesystem::temp_directory_path() /
          ("mapfkc-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// Runs `f`, which must throw InputError whose what() contains `expected`.
inline void expect_input_error(const std::function<void()>& f, const std::string& expected) {
  try {
    f();
    FAIL("no InputError thrown; expected one containing: " << expected);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO("message: " << what);
    CHECK(what.find(expected) != std::string::npos);
  }
}

}  // namespace mapfkc::test
