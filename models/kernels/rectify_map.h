// XfOpenCV's rectification maps (xf::InitUndistortRectifyMapInverse), bit
// for bit: for each pixel (j, i) of the rectified image, where it lies in the
// original camera image. The CPU passes iR = inv(K' R) (K' the new camera
// matrix, R the rectifying rotation), the camera matrix K and the distortion
// coefficients, all as ap_fixed<32,12> (Q12.20: raw / 2^20); every step below
// is Q12.20 arithmetic that truncates towards minus infinity and wraps, as
// ap_fixed<32,12> does:
//   x~ = iR00 j + iR01 i + iR02,  y~ = iR10 j + iR11 i + iR12,
//   w  = iR20 j + iR21 i + iR22,  x = x~ (2 - w),  y = y~ (2 - w)
//   r2 = x^2 + y^2,  kr = 1 + ((k3 r2 + k2) r2 + k1) r2
//   (8 coefficients) kr = kr (1 - ((k6 r2 + k5) r2 + k4) r2)
//   u = fx (x kr + p1 2xy + p2 (2x^2 + r2)) + cx
//   v = fy (y kr + p1 (r2 + 2y^2) + p2 2xy) + cy
// u and v are rounded (half up) to `frac_bits` fractional bits and saturated
// to 1 + bits(max size) integer bits; the maps hold them as float. xf's
// 1/w = 2 - w and 1/(1+t) = 1 - t are first-order approximations, its maps
// have 5 fractional bits (what xf::remap uses) and iR's 20 fractional bits
// leave 1/f (about 5e-4 for a 1080p camera) 10 significant bits: together
// pixels off OpenCV's maps. `wide` models a block that reaches them, for
// comparison: iR in Q2.30, the arithmetic in ap_fixed<48,16> (32 fractional
// bits) and true divisions for both reciprocals.
#pragma once

#include <cstdint>

#include "models/kernels/remap.h"

namespace stereovp::kernels {

/// @brief Parameters of xf::InitUndistortRectifyMapInverse.
struct RectifyMapParams {
  int dist_coeffs = 5;  ///< DC_SIZE: 4 (k1 k2 p1 p2), 5 (+ k3) or 8 (+ k4 k5 k6)
  int frac_bits = 5;    ///< fractional bits of the maps (xf: 5), 1..16
  bool wide = false;    ///< the wide variant above (not xf)
  int max_width = 1920, max_height = 1080;  ///< COLS, ROWS: set the maps' integer bits
  void validate() const;
};

/// @brief The block's inputs, Q12.20 raw words as the firmware writes them
/// (sw/lib/stereo_calibration.h converts a calibration).
struct RectifyMapInputs {
  std::int32_t camera[9] = {};        ///< K, row major
  std::int32_t dist[8] = {};          ///< k1 k2 p1 p2 k3 k4 k5 k6 (unused ones 0)
  std::int32_t inv_rotation[9] = {};  ///< iR = inv(K' R), row major (Q2.30 when wide)
};


struct RectifyMaps {
  MapImage x, y;
};

/// Frame form: the maps of a width x height rectified image.
RectifyMaps rectify_map(const RectifyMapInputs& in, const RectifyMapParams& p, int width, int height);

/// @brief Line-streaming form: line(i, ...) writes map row i (the block
/// emits rows top to bottom, one pixel per clock).
class RectifyMapRows {
 public:
  RectifyMapRows(const RectifyMapInputs& in, const RectifyMapParams& p, int width);
  void line(int i, float* mapx, float* mapy) const;

 private:
  RectifyMapInputs in_;
  RectifyMapParams p_;
  int width_;
};

}  // namespace stereovp::kernels
