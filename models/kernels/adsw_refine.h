// Post-processing of the mini-census + segmentation-based ADSW design (seed
// 002): consistency check with the segmentation, vertical-first bitwise
// disparity voting, inpainting of invalid disparities. Input: both matching
// maps as 16-bit words (disparity 7:0, reference segment 11:8, adsw_matching.h);
// output: the refined left-reference disparity map, 8-bit, every pixel valid.
//
// 1. Consistency: left pixel x with d = D_L(x) is valid when x - d >= 0,
//    |d - D_R(x - d)| < delta and |seg_L(x) - seg_R(x - d)| <= seg_tolerance
//    (the two pixels matched lie in the same luminance segment).
// 2. Voting over the vote x vote window (25 x 25 in the seed), vertical first:
//    per column c, over the window's rows, n_c = number of valid pixels and
//    bit b of the column's vote = 1 when more than half of them have bit b
//    set (bitwise voting: each bit decided on its own); then across the
//    columns, bit b of the result = 1 when sum of n_c over columns whose vote
//    has bit b exceeds half of sum n_c. Pixels outside the image do not vote.
//    The result replaces the centre's disparity when sum n_c >= min_votes;
//    otherwise the pixel stays invalid.
// 3. Inpainting: an invalid pixel takes the smaller of the nearest valid
//    disparities to its left and right in the row (the background), the one
//    that exists if only one does, 0 if the row has none.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/adsw_matching.h"
#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the ADSW refinement block.
struct AdswRefineParams {
  int size = 25;           ///< the voting window, odd, 3..63
  int max_disparity = 64;  ///< D of the matching maps, 1..254
  int delta = 2;           ///< consistent when |D_L - D_R| < delta, 1..255
  int seg_tolerance = 1;   ///< segments of the matched pixels may differ by this, 0..15
  int min_votes = 1;       ///< valid pixels a window needs for its vote, 1..size*size
  void validate() const;
};

/// Step 1 for one row: validity-labelled words (disparity 7:0, bit 8 valid).
void adsw_consistency_row(const std::uint16_t* left, const std::uint16_t* right, int width, const AdswRefineParams& p,
                          std::uint16_t* out);

/// Step 3 for one row: voted[x] < 0 marks an invalid pixel; `nearest_left`
/// is scratch of width entries. Shared with the cross-based refinement.
void inpaint_background_row(const std::int16_t* voted, int width, std::int16_t* nearest_left, std::uint8_t* out);

/// Steps 2 and 3 as a row kernel (see window.h) over the labelled words;
/// rows outside the image are zero words (invalid).
class AdswVoteRowKernel {
 public:
  AdswVoteRowKernel(const AdswRefineParams& p, int width);
  void operator()(const std::uint16_t* const* rows, std::uint8_t* out);

 private:
  AdswRefineParams p_;
  int width_;
  std::vector<std::uint32_t> vote_[8];      // per bit: prefix sums of the counts of columns voting 1
  std::vector<std::uint32_t> count_sum_;    // prefix sums of the columns' valid counts
  std::vector<std::int16_t> voted_;         // -1: invalid
  std::vector<std::int16_t> nearest_left_;  // the nearest valid vote at or left of x, -1: none
};

/// Frame form of the whole refinement.
Image8 adsw_refine(const DisparityWordImage& left, const DisparityWordImage& right, const AdswRefineParams& p);

/// @brief Line-streaming form: push() one line of each map; returns the
/// refined line it completes (nullptr while the vote window fills); flush()
/// after the last line until nullptr.
class AdswRefineStream {
 public:
  AdswRefineStream(const AdswRefineParams& p, int width);
  const std::uint8_t* push(const std::uint16_t* left, const std::uint16_t* right);
  const std::uint8_t* flush() { return stream_.flush(kernel_); }

 private:
  AdswRefineParams p_;
  int width_;
  std::vector<std::uint16_t> labelled_;
  AdswVoteRowKernel kernel_;
  detail::WindowLineStream<std::uint16_t, std::uint8_t> stream_;
};

}  // namespace stereovp::kernels
