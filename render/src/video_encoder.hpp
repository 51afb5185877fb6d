// Frames to an MP4 file through OpenCV's VideoWriter (FFmpeg underneath):
// H.264 (`avc1`) where available, else MPEG-4 Part 2 (`mp4v`) with a warning.
#pragma once

#include <filesystem>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

namespace mapfkc::render {

class VideoEncoder {
 public:
  /// Opens `file` (a temporary stand-in for `target`, which errors name).
  /// Appends to `warnings` when it falls back to mp4v. InputError when the
  /// file cannot be created or no encoder opens.
  VideoEncoder(const std::filesystem::path& file, const std::filesystem::path& target,
               cv::Size size, double fps, std::vector<std::string>& warnings);

  /// Encodes one BGR frame of the opened size.
  void write(const cv::Mat& frame);
  /// Flushes and closes the file; InputError naming the target if nothing
  /// was written.
  void close();

  const std::string& codec() const { return codec_; }
  double encode_s() const { return encode_s_; }  // time spent in write() and close()

 private:
  std::filesystem::path file_;
  std::filesystem::path target_;
  cv::VideoWriter writer_;
  std::string codec_;
  double encode_s_ = 0.0;
};

}  // namespace mapfkc::render
