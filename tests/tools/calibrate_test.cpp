// `stereovp calibrate` on the chessboard pairs of opencv-doc: the board found
// in most pairs, a sub-pixel RMS, and a rectification that puts matched
// corners on the same row: through OpenCV's own maths, and through the xf
// blocks' kernels fed as the firmware feeds them (rectify_map then bilinear
// remap) - corners found again in the rectified pairs lie on the same row:
// 0.1-0.2 px on average, 98% of them within 0.5 px (a few board-edge corners
// of opencv-doc's pairs do not refine well).
#include "tools/calibrate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/kernels/rectify_map.h"
#include "models/kernels/remap.h"

namespace stereovp::calibrate {
namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";

const StereoCalibration& chessboard() {
  static const StereoCalibration c = [] {
    std::vector<std::pair<cv::Mat, cv::Mat>> images;
    for (const auto& [l, r] : read_image_list(kData + "stereo_calib.xml"))
      images.emplace_back(cv::imread(l, cv::IMREAD_GRAYSCALE), cv::imread(r, cv::IMREAD_GRAYSCALE));
    return calibrate(images, Board{}, 0.0);
  }();
  return c;
}

kernels::Image8 to_image(const cv::Mat& m) {
  kernels::Image8 img(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) std::copy(m.ptr<uint8_t>(y), m.ptr<uint8_t>(y) + m.cols, img.row(y));
  return img;
}

cv::Mat to_mat(const kernels::Image8& img) {
  cv::Mat m(img.height, img.width, CV_8U);
  for (int y = 0; y < img.height; ++y) std::copy(img.row(y), img.row(y) + img.width, m.ptr<uint8_t>(y));
  return m;
}

// What the firmware does with the block: words from the calibration, maps from rectify_map, then remap.
cv::Mat rectify_like_the_vp(const cv::Mat& img, const stereo_calib_t& block, int side, int win_rows) {
  kernels::RectifyMapInputs in;
  EXPECT_TRUE(stereo_rectify_words(&block.camera[side], block.dist_coeffs, 20, in.camera, in.dist, in.inv_rotation));
  kernels::RectifyMapParams p;
  p.dist_coeffs = int(block.dist_coeffs);
  p.max_width = img.cols, p.max_height = img.rows;
  const kernels::RectifyMaps maps = kernels::rectify_map(in, p, img.cols, img.rows);
  kernels::RemapParams rp;
  rp.win_rows = win_rows;
  kernels::RemapStats stats;
  const kernels::Image8 out = kernels::remap(to_image(img), maps.x, maps.y, rp, &stats);
  EXPECT_EQ(stats.window_misses, 0u) << "remap_window_rows() is too small";
  return to_mat(out);
}

TEST(Calibrate, FindsTheBoardAndCalibratesToSubPixel) {
  const StereoCalibration& c = chessboard();
  EXPECT_GE(c.pairs, 10) << "of opencv-doc's 13 pairs";
  EXPECT_EQ(c.image, cv::Size(640, 480));
  EXPECT_LT(c.rms, 0.3);
  const RowError e = row_error(c);
  EXPECT_LT(e.mean, 0.2);
  EXPECT_GE(e.within_half, 0.98);
  EXPECT_LT(e.max, 1.0);
}

TEST(Calibrate, TheXfBlocksPutMatchedCornersOnTheSameRow) {
  const StereoCalibration& c = chessboard();
  const stereo_calib_t block = calibration_block(c);
  const int win = remap_window_rows(c);
  std::vector<std::vector<cv::Point2f>> found[2];
  for (const auto& [lf, rf] : read_image_list(kData + "stereo_calib.xml")) {
    const cv::Mat l = rectify_like_the_vp(cv::imread(lf, cv::IMREAD_GRAYSCALE), block, 0, win);
    const cv::Mat r = rectify_like_the_vp(cv::imread(rf, cv::IMREAD_GRAYSCALE), block, 1, win);
    std::vector<cv::Point2f> cl, cr;
    if (!cv::findChessboardCorners(l, cv::Size(9, 6), cl) || !cv::findChessboardCorners(r, cv::Size(9, 6), cr)) continue;
    const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
    cv::cornerSubPix(l, cl, cv::Size(7, 7), cv::Size(-1, -1), stop);
    cv::cornerSubPix(r, cr, cv::Size(7, 7), cv::Size(-1, -1), stop);
    found[0].push_back(cl);
    found[1].push_back(cr);
  }
  EXPECT_GE(found[0].size(), 8u) << "boards found again in the rectified pairs";
  const RowError e = row_error(found[0], found[1]);
  EXPECT_LE(e.mean, 0.25);
  EXPECT_GE(e.within_half, 0.98) << "share of matched corners on the same row within 0.5 px";
  RecordProperty("mean_row_difference_px", std::to_string(e.mean));
  RecordProperty("max_row_difference_px", std::to_string(e.max));
}

TEST(Calibrate, WritesTheBlockTheFirmwareReads) {
  const std::string dir = testing::TempDir();
  const std::string yml = dir + "calib_test.yml", bin = dir + "calib_test.bin";
  ASSERT_EQ(run_calibrate_cli({"--list", kData + "stereo_calib.xml", "--out", yml, "--params", bin}), 0);
  std::ifstream in(bin, std::ios::binary);
  stereo_calib_t b{};
  ASSERT_TRUE(in.read(reinterpret_cast<char*>(&b), sizeof b));
  in.get();
  EXPECT_TRUE(in.eof()) << "exactly STEREO_CALIB_SIZE bytes";
  EXPECT_TRUE(stereo_calib_valid(&b, 640, 480));
  EXPECT_EQ(b.dist_coeffs, 5u);
  const StereoCalibration& c = chessboard();
  EXPECT_DOUBLE_EQ(b.camera[1].p[3], c.proj[1].at<double>(0, 3)) << "P2's baseline term";
  cv::FileStorage fs(yml, cv::FileStorage::READ);
  cv::Mat q;
  fs["Q"] >> q;
  EXPECT_DOUBLE_EQ(q.at<double>(3, 2), c.Q.at<double>(3, 2));
  std::remove(yml.c_str());
  std::remove(bin.c_str());
}

TEST(Calibrate, TheIdentityBlockMapsEveryPixelOntoItself) {
  const stereo_calib_t b = identity_block(97, 41);
  ASSERT_TRUE(stereo_calib_valid(&b, 97, 41));
  cv::Mat img(41, 97, CV_8U);
  cv::randu(img, 0, 256);
  for (int side = 0; side < 2; ++side)
    EXPECT_EQ(cv::norm(rectify_like_the_vp(img, b, side, 2), img, cv::NORM_INF), 0.0) << "camera " << side;
}

TEST(Calibrate, ChecksTheRowsOfARectifiedPair) {
  const StereoCalibration& c = chessboard();
  const stereo_calib_t block = calibration_block(c);
  const int win = remap_window_rows(c);
  const std::string l = testing::TempDir() + "rows_l.png", r = testing::TempDir() + "rows_r.png";
  cv::imwrite(l, rectify_like_the_vp(cv::imread(kData + "left05.jpg", cv::IMREAD_GRAYSCALE), block, 0, win));
  cv::imwrite(r, rectify_like_the_vp(cv::imread(kData + "right05.jpg", cv::IMREAD_GRAYSCALE), block, 1, win));
  testing::internal::CaptureStdout();
  EXPECT_EQ(run_calibrate_cli({"--check-rows", l, r}), 0);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("rows of 54 matched corners"), std::string::npos);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate_cli({"--check-rows", l, kData + "aloeL.jpg"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("board is not in both images"), std::string::npos);
  std::remove(l.c_str());
  std::remove(r.c_str());
}

TEST(Calibrate, BadInputSaysWhatIsWrong) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate_cli({"--pair", "/nonexistent/l.png", "/nonexistent/r.png"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("/nonexistent/l.png: cannot read it as an image"),
            std::string::npos);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate_cli({"--list", kData + "stereo_calib.xml", "--board", "9by6"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--board: '9by6' is not COLSxROWS"), std::string::npos);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate_cli({"--pair", kData + "left01.jpg", kData + "left01.jpg", "--board", "7x7"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("needs at least 3"), std::string::npos);
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate_cli({"--identity", "640x480"}), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("--identity needs --params"), std::string::npos);
}

}  // namespace
}  // namespace stereovp::calibrate
