// XfOpenCV's semi-global matcher (xf::SemiGlobalBM), bit for bit.
//
// Cost: 5x5 census of both images (census.h, Border::zero: 24 bits, pixels
// outside the image are 0), C(x, d) = popcount(L(x) ^ R(x-d)) for d in
// 0..N-1, with R(x-d) = 0 (the census code zero) left of the image.
// Aggregation along R directions r, each from its previous pixel q = p - r:
//   L_r(p, d) = C(p, d) + min(L_r(q, d), L_r(q, d-1) + P1, L_r(q, d+1) + P1,
//                             min_k L_r(q, k) + P2) - min_k L_r(q, k),
// with d-1 and d+1 left out at the ends of the range, and L_r(p, d) = C(p, d)
// where q lies outside the image. xf's directions, in its order: from the
// left, from the upper left, from above, from the upper right; R = 2 uses
// the first two, R = 3 the first three, R = 4 all four. Every L_r stays
// below 25 + P2, so xf's 8-bit arithmetic is exact (P2 <= 100).
// Disparity: argmin over d of sum_r L_r(p, d), the smallest d on ties; the
// output is that integer (8 bits, 0..N-1), there is no invalid value.
// The parallel units only set the timing (models/accel/sgbm.cpp).
#pragma once

#include <cstdint>
#include <memory>

#include "models/kernels/census.h"
#include "models/kernels/image.h"
#include "models/kernels/simd.h"

namespace stereovp::kernels {

/// @brief Parameters of xf::SemiGlobalBM.
struct SgbmParams {
  int num_disparities = 64;  ///< N candidates 0..N-1, 2..256
  int directions = 4;        ///< R: 2, 3 or 4
  int p1 = 20;               ///< small penalty, p1 < p2
  int p2 = 40;               ///< large penalty, <= 100
  void validate() const;
};

/// Frame form: left and right of the same size.
Image8 sgbm(const Image8& left, const Image8& right, const SgbmParams& p, KernelIsa isa = KernelIsa::Auto);

/// @brief Line-streaming form: push() one line of each image, top to bottom;
/// each returns the disparity line it completes (line y once census line y,
/// i.e. input line y+2, is in) or nullptr; then flush() until nullptr. Keeps
/// four census lines of each image and, per direction from the row above,
/// one line of N costs and their minima (xf's Lr and Lr_min buffers).
class SgbmStream {
 public:
  SgbmStream(const SgbmParams& p, int width, KernelIsa isa = KernelIsa::Auto);
  ~SgbmStream();
  SgbmStream(SgbmStream&&) noexcept;
  const std::uint8_t* push(const std::uint8_t* left, const std::uint8_t* right);
  const std::uint8_t* flush();

 private:
  struct Core;
  CensusStream left_, right_;
  std::unique_ptr<Core> core_;
};

}  // namespace stereovp::kernels
