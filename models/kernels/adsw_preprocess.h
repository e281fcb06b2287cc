// Pre-processing of the mini-census + segmentation-based ADSW matcher (seed 002,
// Li, Huang, Claesen): one 7x7 register window per image gives each pixel a
// 12-bit record (2 + 6 + 4 bits) for the matching stage's line buffers.
//
// Record layout (low 12 bits of a 16-bit word, upper 4 bits zero):
//   bits 3:0   segment: the luminance segment of the pixel, from the centre
//              column of the window: (Y[y-1] + 2 Y[y] + Y[y+1]) >> 6, 0..15;
//   bits 9:4   mini-census: bit i = 1 when Y(p + o_i) < Y(p), for the six
//              offsets o_0..o_5 = (-2,-2) (2,-2) (-3,0) (3,0) (-2,2) (2,2)
//              (dx, dy), none in the centre column;
//   bits 11:10 AWDE window code: S = sum over the 7x7 block of |Y(q) - Y(p)|
//              (48 times the mean absolute deviation from the centre pixel);
//              0 (flat: the largest window) when S < 48 mad_low, 1 when
//              S < 48 mad_high, else 2 (textured: the smallest window).
// The seed fixes the bit budget, the 7x7 window, the six census pixels and the
// centre-column segmentation but not the pixel positions, the segmentation
// rule or the thresholds: those are this model's choices, documented here.
// Pixels outside the image are the replicated edge pixels (window.h).
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

using RecordImage = Image<std::uint16_t>;

namespace adsw {
inline int segment(std::uint16_t r) { return r & 0xF; }
inline int census(std::uint16_t r) { return (r >> 4) & 0x3F; }
inline int window_code(std::uint16_t r) { return (r >> 10) & 0x3; }
inline std::uint16_t record(int seg, int census6, int code) {
  return static_cast<std::uint16_t>(seg | census6 << 4 | code << 10);
}
/// The six mini-census offsets (dx, dy), bit i of the census field.
inline constexpr int kCensusOffsets[6][2] = {{-2, -2}, {2, -2}, {-3, 0}, {3, 0}, {-2, 2}, {2, 2}};
}  // namespace adsw

/// @brief Parameters of the ADSW pre-processing block.
struct AdswPreprocessParams {
  int size = 7;       ///< the register window (fixed 7x7)
  int mad_low = 4;    ///< AWDE: mean absolute deviation below this is flat (code 0)
  int mad_high = 12;  ///< below this medium (code 1), else textured (code 2)
  void validate() const;
};

/// Row kernel (see window.h).
class AdswPreprocessRowKernel {
 public:
  AdswPreprocessRowKernel(const AdswPreprocessParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint16_t* out);

 private:
  int width_;
  int low_sum_, high_sum_;            // 48 x the thresholds
  std::vector<std::uint8_t> padded_;  // 7 rows of width + 6, edges replicated
  std::vector<std::uint16_t> sad_;    // S per pixel of the row
};

/// Frame form.
RecordImage adsw_preprocess(const Image8& in, const AdswPreprocessParams& p);

/// Line-streaming form (see WindowFilterStream).
using AdswPreprocessStream =
    WindowFilterStream<AdswPreprocessRowKernel, AdswPreprocessParams, std::uint8_t, std::uint16_t>;

}  // namespace stereovp::kernels
