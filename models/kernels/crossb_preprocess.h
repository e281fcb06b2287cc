// Pre-processing of the cross-based design with tophat (seed 003): per pixel
// a 20-bit record (32-bit stream word) for the matcher's line buffers.
//
// Record layout:
//   bits 7:0   Y(p), the luminance the cross-based arms are built from;
//   bits 13:8  mini-census of Y: bit i = 1 when Y(p + o_i) < Y(p);
//   bits 19:14 mini-census of the tophat image T, same offsets.
// The six offsets o_0..o_5 = (-1,-2) (1,-2) (-2,0) (2,0) (-1,2) (1,2) (dx, dy)
// lie in a 5x5 window (the seed: 6 bits instead of a 5x5 census's 24; the
// positions are this model's choice).
// Tophat with a linear vertical structuring element of 2 r + 1 pixels (the
// seed's power lines are vertical; radius 3 in its figures):
//   E(x, y) = min over |j| <= r of Y(x, y + j)        (erosion)
//   O(x, y) = max over |j| <= r of E(x, y + j)        (dilation: the opening)
//   T(x, y) = Y(x, y) - O(x, y)                       (white tophat, >= 0)
// Y outside the image is the replicated edge (clamped coordinates), and T is
// that of the replicated image, also at rows outside it: the census of T
// at y reads T(y +- 2), whose openings reach 2 + 2 r rows away, so the block
// holds a 4 r + 5 row window. Seed 003's cost (1), ham(f_C) + ham(g_C), is the
// Hamming distance of both census codes (crossb_matching.h).
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

using CrossRecordImage = Image<std::uint32_t>;

namespace crossb {
inline int luminance(std::uint32_t r) { return int(r & 0xFF); }
inline int census(std::uint32_t r) { return int(r >> 8) & 0x3F; }
inline int tophat_census(std::uint32_t r) { return int(r >> 14) & 0x3F; }
inline std::uint32_t record(int y, int census6, int tophat6) {
  return std::uint32_t(y) | std::uint32_t(census6) << 8 | std::uint32_t(tophat6) << 14;
}
/// The six mini-census offsets (dx, dy), bit i of each census field.
inline constexpr int kCensusOffsets[6][2] = {{-1, -2}, {1, -2}, {-2, 0}, {2, 0}, {-1, 2}, {1, 2}};
/// Rows of the block's window for a tophat radius r.
inline constexpr int window_rows(int r) { return 4 * r + 5; }
}  // namespace crossb

/// @brief Parameters of the pre-processing block.
struct CrossbPreprocessParams {
  int tophat_radius = 3;  ///< r: the structuring element is 2 r + 1 pixels tall, 1..7
  int size = crossb::window_rows(3);  ///< window rows: 4 r + 5 (with_radius sets both)
  static CrossbPreprocessParams with_radius(int r);
  void validate() const;
};

/// Row kernel (see window.h).
class CrossbPreprocessRowKernel {
 public:
  CrossbPreprocessRowKernel(const CrossbPreprocessParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint32_t* out);

 private:
  int width_, r_;
  std::vector<std::uint8_t> eroded_;  // 2 r + 1 rows of E of width
  std::vector<std::uint8_t> tophat_;  // 5 rows of T of width + 4, edges replicated
  std::vector<std::uint8_t> centre_;  // 5 rows of Y of width + 4, edges replicated
  std::vector<std::uint8_t> row_;
};

/// T of the centre row of 4 r + 1 rows (top to bottom); `eroded` holds 2 r + 1 rows of width.
void crossb_tophat_row(const std::uint8_t* const* rows, int width, int radius, std::uint8_t* eroded,
                       std::uint8_t* out);

/// The tophat image alone, by crossb_tophat_row over clamped rows.
Image8 crossb_tophat(const Image8& in, int radius);

/// Frame form.
CrossRecordImage crossb_preprocess(const Image8& in, const CrossbPreprocessParams& p);

/// Line-streaming form (see WindowFilterStream).
using CrossbPreprocessStream =
    WindowFilterStream<CrossbPreprocessRowKernel, CrossbPreprocessParams, std::uint8_t, std::uint32_t>;

}  // namespace stereovp::kernels
