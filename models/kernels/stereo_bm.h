// XfOpenCV's local block matcher (xf::StereoBM), bit for bit.
//
// Both images pass the x-Sobel prefilter (xsobel_prefilter.h, Rows::xf: the
// first and last rows and columns are `cap`). For each left pixel (x, y) and
// disparity D in minD .. minD+N-1 the cost is the SAD over the w x w window,
//   SAD(D) = sum |L(y+i, x+j) - R(y+i, x+j-D)|,  i, j in -r..r, r = (w-1)/2,
// and the winner is the smallest SAD, the largest D on ties. A pixel is
// invalid (output 0) when
//   * it lies in the border: y < r, y > H-1-r, x < minD+N-1+r, x > W-1-r
//     (the window or a candidate would leave the image);
//   * its texture, sum |L - cap| over the window, is below textureThreshold;
//   * (uniquenessRatio > 0) some D' with |D' - D| > 1 has
//     SAD(D') <= SAD(D) + SAD(D)*uniquenessRatio/100 (integer division).
// Otherwise the output is Q12.4: with p = SAD(D-1), n = SAD(D+1) (mirrored at
// the ends of the range: p = n), k = p + n - 2 SAD(D) + |p - n|,
//   out = (256 D + (k ? 256 (p - n) / k : 0) + 15) >> 4   (C division).
// A valid disparity 0 also reads 0. xf evaluates the candidates in N/PU
// passes of PU units; its pass-by-pass bookkeeping gives this same result, so
// the parallel units only set the timing (models/accel/stereo_bm.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/simd.h"
#include "models/kernels/xsobel_prefilter.h"

namespace stereovp::kernels {

using Image16 = Image<std::uint16_t>;

/// @brief Parameters of xf::StereoBM (its xFSBMState and template arguments).
struct StereoBMParams {
  int window = 15;             ///< SAD window side w, odd, 5..21
  int num_disparities = 64;    ///< N candidates, 2..1024
  int min_disparity = 0;       ///< minD >= 0; minD + N - 1 < 4096 (Q12.4)
  int pre_filter_cap = 31;     ///< 1..63
  int uniqueness_ratio = 15;   ///< percent, >= 0; 0 turns the check off
  int texture_threshold = 10;  ///< >= 0
  void validate() const;
};

/// Frame form: left and right of the same size; Q12.4 disparities, 0 = invalid.
Image16 stereo_bm(const Image8& left, const Image8& right, const StereoBMParams& p,
                  KernelIsa isa = KernelIsa::Auto);

/// @brief Line-streaming form: push() one line of each image, top to bottom;
/// each returns the disparity line it completes (line y once prefiltered line
/// y+r is in) or nullptr. After the last line call flush() until it returns
/// nullptr; the stream is then ready for the next frame. Holds w+1
/// prefiltered lines of each image (the block's line buffers) and one column
/// sum per column and candidate.
class StereoBMStream {
 public:
  StereoBMStream(const StereoBMParams& p, int width, KernelIsa isa = KernelIsa::Auto);
  ~StereoBMStream();
  StereoBMStream(StereoBMStream&&) noexcept;
  const std::uint16_t* push(const std::uint8_t* left, const std::uint8_t* right);
  const std::uint16_t* flush();

 private:
  struct Core;
  const std::uint16_t* prefiltered(const std::uint8_t* left, const std::uint8_t* right);

  XSobelStream left_, right_;
  std::unique_ptr<Core> core_;
  bool flushing_ = false;
  int rows_pushed_ = 0;
  int tail_ = 0;  // invalid bottom lines still to emit
};

}  // namespace stereovp::kernels
