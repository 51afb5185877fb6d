// The renderer's output files: the extension check, and PNGs for frames and
// charts (byte-identical for the same pixels).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string_view>

namespace mapfkc::render {

/// True if `path` ends in `extension` (given in lower case), in any case.
bool has_extension(const std::filesystem::path& path, std::string_view extension);

/// Encodes `image` (BGR) as PNG into `file`, the temporary stand-in for
/// `target` (which errors name).
void write_png(const cv::Mat& image, const std::filesystem::path& file,
               const std::filesystem::path& target);

}  // namespace mapfkc::render
