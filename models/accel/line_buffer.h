// BRAM line buffers of the window blocks and their RAMB18 count.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace stereovp {

/// @brief RAMB18 primitives for one line-buffer memory of `depth` words of
/// rows x bits. A C++ port of gen/resources.py bram18k_shape() (the one
/// formula; the generator's Yosys test checks synthesis infers it): the k-1
/// rows share one memory of one word per column, tiled on the cheapest RAMB18
/// aspect ratio (16Kx1 .. 512x36).
inline unsigned bram18k_count(unsigned rows, unsigned depth, unsigned bits) {
    if (rows == 0 || depth == 0 || bits == 0) return 0;
    static constexpr unsigned shapes[][2] = {{16384, 1}, {8192, 2}, {4096, 4}, {2048, 9}, {1024, 18}, {512, 36}};
    const unsigned width = rows * bits;
    unsigned best = ~0u;
    for (const auto& s : shapes) {
        const unsigned n = ((depth + s[0] - 1) / s[0]) * ((width + s[1] - 1) / s[1]);
        if (n < best) best = n;
    }
    return best;
}

/// @brief One block's line buffers: k-1 rows of max_width pixels.
struct LineBuffer {
    std::string name;
    unsigned rows = 0;   ///< image rows held (window - 1)
    unsigned depth = 0;  ///< words per row = max_width
    unsigned bits = 0;   ///< bits per pixel
    unsigned bram18k() const { return bram18k_count(rows, depth, bits); }
    nlohmann::json report() const {
        return {{"name", name}, {"rows", rows}, {"depth", depth}, {"bits", bits}, {"bram18k", bram18k()}};
    }
};

}  // namespace stereovp
