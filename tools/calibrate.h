// Stereo calibration from chessboard pairs (OpenCV calib3d), written as an
// OpenCV FileStorage file and as the firmware's calibration block
// (sw/lib/stereo_calibration.h). The host side of the thesis's calibration
// stage: `stereovp calibrate`.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/lib/stereo_calibration.h"

namespace stereovp::calibrate {

/// @brief The chessboard: inner corners per row and column, square side.
struct Board {
  cv::Size corners{9, 6};
  double square = 1.0;  ///< the unit of T and Q
};

/// @brief Both cameras' intrinsics and the rectification, OpenCV's names.
struct StereoCalibration {
  cv::Size image;
  cv::Mat k[2], dist[2];  ///< camera matrices, distortion (k1 k2 p1 p2 k3)
  cv::Mat R, T, E, F;     ///< right camera pose relative to the left
  cv::Mat rect[2], proj[2], Q;  ///< stereoRectify's R1 R2, P1 P2, Q
  double rms = 0;         ///< stereoCalibrate's reprojection error, pixels
  int pairs = 0;          ///< pairs whose boards were found in both views
  std::vector<std::vector<cv::Point2f>> corners[2];  ///< per used pair, per view
};

/// OpenCV's image list (stereo_calib.xml: left, right, left, ...), paths
/// relative to the list's directory. Throws std::invalid_argument.
std::vector<std::pair<std::string, std::string>> read_image_list(const std::string& xml);

/// Finds the board in every pair (sub-pixel corners), calibrates each camera,
/// then the pair, then rectifies (alpha as stereoRectify's: 0 keeps valid
/// pixels only, 1 every source pixel). Throws std::invalid_argument when
/// fewer than 3 pairs show the board in both views.
StereoCalibration calibrate(const std::vector<std::pair<cv::Mat, cv::Mat>>& pairs, const Board& board,
                            double alpha);

/// The firmware's calibration block of a calibration.
stereo_calib_t calibration_block(const StereoCalibration& c);
/// A block whose maps are the identity at width x height (K = I, no
/// distortion, R = I, P = [I | 0]: every coordinate exact in Q12.20), for
/// pairs that are rectified already (Middlebury's).
stereo_calib_t identity_block(int width, int height);

/// @brief |y_left - y_right| of matched corners after rectification, pixels.
struct RowError {
  long corners = 0;
  double mean = 0, p95 = 0, max = 0;
  double within_half = 0;  ///< share of corners within 0.5 px
};
/// Of matched corner lists (pair by pair, corner by corner).
RowError row_error(const std::vector<std::vector<cv::Point2f>>& left, const std::vector<std::vector<cv::Point2f>>& right);
/// Of the calibration's own corners, rectified by cv::undistortPoints with
/// each camera's R and P.
RowError row_error(const StereoCalibration& c);

/// Rows a remap window must span for this rectification: 2 ceil(d) + 2 for
/// the largest vertical displacement d of the maps inside the image.
int remap_window_rows(const StereoCalibration& c);

/// `calibrate --list XML | --pair LEFT RIGHT ... [--board WxH] [--square S]
/// [--alpha A] [--out FILE.yml] [--params FILE.bin]`: prints the pairs used,
/// the RMS error, the rectified row error and the remap window;
/// `calibrate --identity WxH --params FILE.bin`: writes identity_block();
/// `calibrate --check-rows LEFT RIGHT [--board WxH]`: the row error of the
/// board corners found in an already rectified pair (e.g. the VP's).
/// Returns 0, or 2 with a message on stderr.
int run_calibrate_cli(const std::vector<std::string>& args);

}  // namespace stereovp::calibrate
