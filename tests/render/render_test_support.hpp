// Helpers for the renderer's tests: the fixture plan and report, image
// comparison with a tolerance, and golden frames (rewritten only when the
// environment sets UPDATE_GOLDEN=1).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "test_support.hpp"

namespace mapfkc::test {

inline Plan small_plan() { return read_plan(data("render/small_plan.json")); }
inline Report small_report() { return read_report(data("render/small_report.json")); }

inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// How two images of one size differ.
struct ImageDifference {
  double mean = 0.0;          // mean absolute difference per channel, 0..255
  double large_fraction = 0;  // fraction of pixels with a channel off by more than 48
};

inline ImageDifference compare_images(const cv::Mat& a, const cv::Mat& b) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.type() == b.type());
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  ImageDifference d;
  d.mean = cv::mean(diff.reshape(1))[0];
  cv::Mat per_pixel;
  cv::Mat channels = diff.reshape(1, static_cast<int>(diff.total()));
  cv::reduce(channels, per_pixel, 1, cv::REDUCE_MAX);
  d.large_fraction = cv::countNonZero(per_pixel > 48) / static_cast<double>(diff.total());
  return d;
}

/// Compares the PNG at `produced` with the golden frame `name`; with
/// UPDATE_GOLDEN=1 in the environment, replaces the golden frame instead.
inline void check_golden(const std::filesystem::path& produced, const std::string& name) {
  const std::filesystem::path golden = std::filesystem::path(MAPFKC_GOLDEN) / "render" / name;
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    std::filesystem::copy_file(produced, golden, std::filesystem::copy_options::overwrite_existing);
    MESSAGE("updated golden frame " << golden);
    return;
  }
  INFO("golden frame " << golden << " (regenerate with UPDATE_GOLDEN=1)");
  REQUIRE(std::filesystem::exists(golden));
  const ImageDifference d =
      compare_images(cv::imread(produced.string()), cv::imread(golden.string()));
  CHECK(d.mean < 1.0);
  CHECK(d.large_fraction < 0.005);
}

}  // namespace mapfkc::test
