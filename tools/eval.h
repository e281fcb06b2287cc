// Disparity accuracy metric: the one implementation used by the CLI, the
// benchmarks and the tests.
//
// Pixels are counted only where the ground truth is valid: finite and not
// invalid_gt (Middlebury 2006: 0; 2014 PFM files: inf). Values are converted
// to pixels as raw * scale. A valid-GT pixel is "bad-t" when its estimate is
// invalid or |est - gt| > t (strictly more than t pixels off). An estimate is
// invalid when it is not finite, negative (unless allowed), or one of the
// listed invalid values; 0 is a valid disparity unless listed. density =
// valid estimates among valid-GT pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace stereovp::eval {

/// @brief How to read the two images.
struct EvalOptions {
  double scale_estimate = 1.0;  ///< pixels per raw estimate unit (StereoBM: 1/16)
  double scale_gt = 1.0;        ///< pixels per raw GT unit (Aloe downscaled by s: s)
  std::vector<double> invalid_estimate;  ///< raw estimate values meaning "no disparity"
  bool negative_estimate_invalid = true;  ///< raw estimate < 0 is invalid (OpenCV: -16)
  double invalid_gt = 0.0;      ///< raw GT value meaning unknown (Middlebury: 0)
};

/// @brief Result; percentages are of valid-GT pixels (0 when there are none).
struct EvalResult {
  std::int64_t valid_gt = 0;        ///< pixels with valid ground truth
  std::int64_t valid_estimate = 0;  ///< of those, pixels with a valid estimate
  std::int64_t bad1_count = 0;      ///< invalid or off by more than 1 pixel
  std::int64_t bad2_count = 0;      ///< invalid or off by more than 2 pixels
  std::int64_t within10_count = 0;  ///< valid and within 10 pixels (the thesis's accuracy metric)
  double bad1 = 0.0;                ///< percent
  double bad2 = 0.0;                ///< percent
  double density = 0.0;             ///< percent
  double within10 = 0.0;            ///< percent
};

/// Single-channel estimate and GT of equal size, any of CV_8U, CV_16U, CV_16S,
/// CV_32S, CV_32F, CV_64F. Throws std::invalid_argument otherwise.
EvalResult evaluate(const cv::Mat& estimate, const cv::Mat& gt, const EvalOptions& opt);

/// Resizes ground truth with nearest neighbour so unknown (0) pixels are not
/// blended into known ones; raw values are unchanged: the caller sets
/// scale_gt = size.width / gt.cols.
cv::Mat resize_ground_truth(const cv::Mat& gt, cv::Size size);

/// One line: "bad-1 12.34%  bad-2 8.76%  density 91.20%  (N valid-GT pixels)  within-10 95.10%".
std::string format_result(const EvalResult& r);

/// `eval --disparity D --gt G [--scale S] [--gt-scale S] [--invalid V]...`:
/// reads both images unchanged (8/16-bit PNG, or PFM by its magic), resizes GT to the estimate when
/// sizes differ (setting the GT scale from the width ratio unless --gt-scale
/// is given), prints format_result. Returns 0, or 2 with a message on stderr.
/// With --events the arguments are disparity events' (run_pcm_cli, tools/pcm.h).
int run_eval_cli(const std::vector<std::string>& args);

}  // namespace stereovp::eval
