// Stereo matching of the cross-based design with tophat (seed 003): the
// initial cost of seed 003's equation (1) aggregated over cross-based support
// regions, vertical first with integral rows, and winner-take-all, for the
// left-reference and the right-reference map at once.
//
// For the left-reference map, centre p = (x, y), candidate d in 0..D with
// x - d >= 0, and the records of crossb_preprocess.h:
//   e(q, d) = ham(f(q), f'(q - d)) + tophat_weight * ham(g(q), g'(q - d))
// (f the mini-census of the image, g that of its tophat, primes the right
// image); E(p, d) = sum of e(q, d) over q in U(p), the vertical-first
// cross-based region of p in the left image (cross_arms.h: arms by
// |Y(q) - Y(p)| < tau up to max_arm, at least 1). U(p) does not depend on d,
// so E needs no normalisation; D_L(p) = the d with the smallest E (the
// smallest d on a tie). The right-reference map swaps the images: p in the
// right image, its region from the right image, q + d in the left one,
// x + d < W. Coordinates outside the image are clamped (replicated edges).
// tophat_weight 0 leaves the census term alone (the ablation's baseline).
//
// Output words (16 bits): bits 7:0 the disparity, bits 15:8 Y of the
// reference pixel, from which the refinement rebuilds the same regions.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/crossb_preprocess.h"
#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

using CrossDisparityImage = Image<std::uint16_t>;

/// @brief Parameters of the cross-based matching block.
struct CrossbMatchingParams {
  int max_arm = 15;        ///< L: the longest arm, 1..31
  int size = 31;           ///< window rows 2 L + 1 (with_arm sets both)
  int tau = 20;            ///< arms grow while |Y(q) - Y(p)| < tau, 1..255
  int max_disparity = 64;  ///< D: candidates 0..D, at most 254
  int tophat_weight = 1;   ///< multiplier of the tophat census's Hamming distance, 0..3
  static CrossbMatchingParams with_arm(int max_arm);
  void validate() const;
};

/// Both maps of one pair.
struct CrossDisparities {
  CrossDisparityImage left;
  CrossDisparityImage right;
};

/// Row kernel (see window.h) over packed records: the left record in bits
/// 31:0, the right one in bits 63:32 of each word; writes the left-reference
/// word in bits 15:0 and the right-reference word in bits 31:16.
class CrossbMatchingRowKernel {
 public:
  CrossbMatchingRowKernel(const CrossbMatchingParams& p, int width);
  void operator()(const std::uint64_t* const* rows, std::uint32_t* out);

 private:
  struct Plane {  // one image's fields of the window rows, padded by L + D each side
    std::vector<std::uint8_t> y, census, tophat;
  };
  void unpack(const std::uint64_t* const* rows);
  // Winner per pixel of one direction: sign -1 matches left to right, +1 right to left.
  void match(const Plane& ref, const Plane& other, int sign, std::uint8_t* best);

  CrossbMatchingParams p_;
  int width_, pad_, stride_, span_;  // span_: columns -L .. W + L - 1
  Plane left_, right_;
  std::vector<const std::uint8_t*> rows_;
  std::vector<std::uint8_t> arm_left_, arm_right_, arm_up_, arm_down_, masks_;
  std::vector<std::uint16_t> sums_;
  std::vector<std::uint32_t> integral_, best_cost_;
  std::vector<std::uint8_t> best_lr_, best_rl_;
};

/// Frame form; the record images must have the same size.
CrossDisparities crossb_match(const CrossRecordImage& left, const CrossRecordImage& right,
                              const CrossbMatchingParams& p);

/// Line-streaming form over packed record lines (see WindowFilterStream).
using CrossbMatchingStream =
    WindowFilterStream<CrossbMatchingRowKernel, CrossbMatchingParams, std::uint64_t, std::uint32_t>;

}  // namespace stereovp::kernels
