// An 8-bit grey image in memory: row-major, stride = width.
#pragma once
#include <cstdint>
#include <vector>

namespace stereovp {

/// @brief What --load stores and --dump reads: one byte per pixel.
struct GreyImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
};

}  // namespace stereovp
