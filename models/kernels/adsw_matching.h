// Stereo matching of the mini-census + segmentation-based ADSW design (seed
// 002): adaptive support weights from the pre-processing records of both
// images, weighted Hamming costs, normalisation and winner-take-all, for the
// left-reference and the right-reference disparity map at once.
//
// For the left-reference map, centre p = (x, y), candidate d in 0..D with
// x - d >= 0, window offsets (dx, dy) with max(|dx|, |dy|) <= r(p), where
// r(p) = max(1, R >> code(p)), R = (window - 1) / 2 and code(p) the AWDE code
// of p (3 reads as 2). With q = p + (dx, dy) in the left image and
// q' = q - (d, 0), p' = p - (d, 0) in the right image:
//   spatial term  m = (|dx| + |dy|) >> spatial_shift     (Manhattan distance)
//   weight shifts kL = min(K, |seg(q) - seg(p)| + m), kR = min(K, |seg(q') - seg(p')| + m)
//   weight        w = 2^(2K - kL - kR)  (the scale-and-truncate approximation
//                 of exp(-dc/gc - dg/gp): a power of two, so costs are shifted)
//   cost          C(d) = floor(2^8 sum w H(q, q') / sum w),  H = popcount of
//                 the two 6-bit mini-census codes
// and D_L(p) = the d with the lowest C (the smallest d on a tie). The
// right-reference map swaps the images: p in the right image, q' = q + (d, 0)
// in the left one, x + d < W, r from the right pixel's code. Coordinates
// outside the image are clamped (replicated edges), as in every window block.
// K is weight_limit, the largest shift per image.
//
// Output words (16 bits): bits 7:0 the disparity, bits 11:8 the segment of the
// reference pixel, for the consistency check of the post-processing.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/adsw_preprocess.h"
#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

using DisparityWordImage = Image<std::uint16_t>;

/// @brief Parameters of the ADSW matching block.
struct AdswMatchingParams {
  int size = 11;           ///< largest aggregation window (AWDE code 0), odd, 3..31
  int max_disparity = 64;  ///< D: candidates 0..D, at most 254
  int weight_limit = 3;    ///< K: largest weight shift per image, 1..6
  int spatial_shift = 2;   ///< the Manhattan distance is divided by 2^spatial_shift, 0..4
  int radius(int code) const;
  void validate() const;
};

/// Both maps of one pair (16-bit words: disparity and reference segment).
struct AdswDisparities {
  DisparityWordImage left;
  DisparityWordImage right;
};

/// Row kernel (see window.h) over packed records: left record in bits 15:0,
/// right record in bits 31:16 of each word; writes the left-reference word in
/// bits 15:0 and the right-reference word in bits 31:16.
class AdswMatchingRowKernel {
 public:
  AdswMatchingRowKernel(const AdswMatchingParams& p, int width);
  void operator()(const std::uint32_t* const* rows, std::uint32_t* out);

 private:
  struct Plane {  // one image's fields of the window rows, padded by R + D each side
    std::vector<std::uint8_t> seg, census;
    std::vector<std::uint8_t> radius;  // r(p) of the centre row
  };
  void unpack(const std::uint32_t* const* rows);
  // Winner per pixel of one direction: sign -1 matches left to right, +1 right to left.
  void match(const Plane& ref, const Plane& other, int sign, std::uint8_t* best);

  AdswMatchingParams p_;
  int width_, pad_, stride_;
  Plane left_, right_;
  std::vector<std::uint32_t> num_, den_;
  std::vector<std::uint16_t> best_cost_;
  std::vector<std::uint8_t> best_lr_, best_rl_;
};

/// Frame form; the record images must have the same size.
AdswDisparities adsw_match(const RecordImage& left, const RecordImage& right, const AdswMatchingParams& p);

/// Line-streaming form over packed record lines (see WindowFilterStream).
using AdswMatchingStream = WindowFilterStream<AdswMatchingRowKernel, AdswMatchingParams, std::uint32_t, std::uint32_t>;

}  // namespace stereovp::kernels
