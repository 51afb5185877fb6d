#include "video_encoder.hpp"

#include <chrono>
#include <fstream>
#include <system_error>

#include "mapfkc/format/input_error.hpp"

namespace mapfkc::render {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& file, const std::filesystem::path& target,
                           cv::Size size, double fps, std::vector<std::string>& warnings)
    : file_(file), target_(target) {
  // A file we cannot create is the user's problem, not a missing encoder.
  if (!std::ofstream(file, std::ios::binary)) {
    throw InputError(target.string(), "", "cannot write: cannot create a file in its folder");
  }
  if (writer_.open(file.string(), cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size)) {
    codec_ = "avc1";
    return;
  }
  if (writer_.open(file.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size)) {
    codec_ = "mp4v";
    warnings.push_back(
        "the H.264 encoder (avc1) is not available; wrote MPEG-4 Part 2 (mp4v) instead, which is "
        "larger and not played by web browsers");
    return;
  }
  throw InputError(target.string(), "", "cannot write: no MP4 video encoder (avc1 or mp4v) opens");
}

void VideoEncoder::write(const cv::Mat& frame) {
  const Clock::time_point start = Clock::now();
  writer_.write(frame);
  encode_s_ += seconds_since(start);
}

void VideoEncoder::close() {
  const Clock::time_point start = Clock::now();
  writer_.release();
  encode_s_ += seconds_since(start);
  std::error_code ec;
  if (std::filesystem::file_size(file_, ec) == 0 || ec) {
    throw InputError(target_.string(), "", "cannot write: the encoder wrote nothing");
  }
}

}  // namespace mapfkc::render
