// PGM (P5, 8-bit) and raw 8-bit images without OpenCV, so runs on such
// inputs and outputs never load it (platform/opencv_module.h).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platform/grey_image.h"

namespace stereovp {

/// The file's image if it is a binary PGM with maxval 255; nullopt for any
/// other content (left to OpenCV), `file` then untouched. Throws
/// std::runtime_error naming the defect for a P5 header whose data is short.
/// The pixels are moved out of `file` (no copy of a large image).
std::optional<GreyImage> decode_pgm(std::vector<uint8_t>& file);

/// "P5\nW H\n255\n" and the pixels.
std::vector<uint8_t> encode_pgm(const GreyImage& image);

}  // namespace stereovp
