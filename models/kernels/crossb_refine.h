// Refinement of the cross-based design with tophat (seed 003): local
// high-confidence voting (Lu, Lafruit, Catthoor, seed 003's [14]) over the
// cross-based support regions, then Design A's inpainting. Input: both
// matching maps as 16-bit words (disparity 7:0, Y of the reference pixel
// 15:8, crossb_matching.h); output: the refined left-reference map, 8-bit,
// every pixel valid.
//
// 1. Reliability: left pixel x with d = D_L(x) is reliable when x - d >= 0 and
//    |d - D_R(x - d)| < delta (left-right consistency).
// 2. Voting, seed 003's equation (3): alpha_p(d) = the number of reliable
//    pixels with disparity d in U(p), the vertical-first cross-based region of
//    p in the left image (cross_arms.h, the matcher's max_arm and tau);
//    d*(p) = the d with the largest alpha_p (the smallest d on a tie), for
//    every pixel that has a reliable pixel in U(p); the others stay invalid.
// 3. Inpainting (adsw_refine.h): an invalid pixel takes the smaller of the
//    nearest valid disparities left and right in its row.
// Coordinates outside the image are clamped (replicated rows and columns,
// reliability included), as in the matcher.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/crossb_matching.h"
#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the cross-based refinement block.
struct CrossbRefineParams {
  int max_arm = 15;        ///< L of the regions, 1..31 (the matcher's)
  int size = 31;           ///< window rows 2 L + 1 (with_arm sets both)
  int tau = 20;            ///< the regions' similarity threshold, 1..255 (the matcher's)
  int max_disparity = 64;  ///< D of the matching maps, 1..254
  int delta = 2;           ///< reliable when |D_L - D_R| < delta, 1..255
  static CrossbRefineParams with_arm(int max_arm);
  void validate() const;
};

/// Step 1 for one row: labelled words (disparity 7:0, bit 8 reliable, Y 16:9).
void crossb_reliability_row(const std::uint16_t* left, const std::uint16_t* right, int width,
                            const CrossbRefineParams& p, std::uint32_t* out);

/// Steps 2 and 3 as a row kernel (see window.h) over the labelled words.
class CrossbVoteRowKernel {
 public:
  CrossbVoteRowKernel(const CrossbRefineParams& p, int width);
  void operator()(const std::uint32_t* const* rows, std::uint8_t* out);

 private:
  CrossbRefineParams p_;
  int width_, span_;  // span_: columns -L .. W + L - 1
  std::vector<std::uint8_t> y_, disp_;  // 2 L + 1 rows of span_, edges replicated; disp_ 0xFF: unreliable
  std::vector<const std::uint8_t*> rows_;
  std::vector<std::uint8_t> arm_left_, arm_right_, arm_up_, arm_down_, masks_;
  std::vector<std::uint16_t> sums_;
  std::vector<std::uint32_t> integral_, best_votes_;
  std::vector<std::int16_t> voted_, nearest_left_;
};

/// Frame form of the whole refinement.
Image8 crossb_refine(const CrossDisparityImage& left, const CrossDisparityImage& right, const CrossbRefineParams& p);

/// @brief Line-streaming form: push() one line of each map; returns the
/// refined line it completes (nullptr while the window fills); flush() after
/// the last line until nullptr.
class CrossbRefineStream {
 public:
  CrossbRefineStream(const CrossbRefineParams& p, int width);
  const std::uint8_t* push(const std::uint16_t* left, const std::uint16_t* right);
  const std::uint8_t* flush() { return stream_.flush(kernel_); }

 private:
  CrossbRefineParams p_;
  int width_;
  std::vector<std::uint32_t> labelled_;
  CrossbVoteRowKernel kernel_;
  detail::WindowLineStream<std::uint32_t, std::uint8_t> stream_;
};

}  // namespace stereovp::kernels
