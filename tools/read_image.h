// cv::imread for the tools (eval, calibrate, the reference tools): only files
// in the formats of platform/image_format.h reach OpenCV's decoders.
#pragma once

#include <string>

#include <opencv2/imgcodecs.hpp>

#include "platform/image_format.h"

namespace stereovp::tools {

/// @brief The image, or an empty Mat when it cannot be read or is not in one of
/// kDecodableImageFormats.
inline cv::Mat read_image(const std::string& path, int flags) {
  return decodable_image_file(path) ? cv::imread(path, flags) : cv::Mat();
}

}  // namespace stereovp::tools
