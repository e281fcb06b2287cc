#include "tools/eval.h"
#include "tools/pfm.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace stereovp::eval {
namespace {

cv::Mat u8(int rows, int cols, std::initializer_list<int> v) {
  cv::Mat m(rows, cols, CV_8U);
  auto it = v.begin();
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(*it++);
  }
  return m;
}

// 2x5 = 10 pixels, 2 with unknown GT (0) -> 8 counted.
//   GT:  10 10 10 10  0
//        20 20 20 20  0
//   est: 10 11 12 13 99      errors 0 1 2 3 (ignored)
//        65 20 17 65 65      invalid, 0, 3, invalid (ignored)
// bad-1 (err > 1 or invalid): 12, 13, 65, 17, 65 -> 5/8 = 62.5%
// bad-2 (err > 2 or invalid): 13, 65, 17, 65     -> 4/8 = 50%
// density: 6/8 = 75%
TEST(Eval, HandMadeIntegerMaps) {
  const cv::Mat gt = u8(2, 5, {10, 10, 10, 10, 0, 20, 20, 20, 20, 0});
  const cv::Mat est = u8(2, 5, {10, 11, 12, 13, 99, 65, 20, 17, 65, 65});
  EvalOptions opt;
  opt.invalid_estimate = {65};
  const EvalResult r = evaluate(est, gt, opt);
  EXPECT_EQ(r.valid_gt, 8);
  EXPECT_EQ(r.valid_estimate, 6);
  EXPECT_EQ(r.bad1_count, 5);
  EXPECT_EQ(r.bad2_count, 4);
  EXPECT_DOUBLE_EQ(r.bad1, 62.5);
  EXPECT_DOUBLE_EQ(r.bad2, 50.0);
  EXPECT_DOUBLE_EQ(r.density, 75.0);
}

// OpenCV-style x16 estimate against a GT at twice the resolution's scale:
//   GT raw (scale 0.5):    20   20   20   40
//   est raw (scale 1/16): 160  176  -16  336   -> px 10, 11, invalid, 21
//   GT px:                 10   10   10   20   -> errors 0, 1, -, 1
// "more than t" is strict: an error of exactly 1 is not bad-1.
// bad-1 = 1/4 = 25%, bad-2 = 25%, density 75%.
// The thesis's metric: valid and at most 10 px off (inclusive), of valid-GT pixels.
//   GT:  30 30 30 30 30      est: 30 40 41 20 (invalid 65)   errors 0, 10, 11, 10, invalid
// within-10: 30, 40, 20 -> 3/5 = 60%
TEST(Eval, WithinTenPixels) {
  const cv::Mat gt = u8(1, 5, {30, 30, 30, 30, 30});
  const cv::Mat est = u8(1, 5, {30, 40, 41, 20, 65});
  EvalOptions opt;
  opt.invalid_estimate = {65};
  const EvalResult r = evaluate(est, gt, opt);
  EXPECT_EQ(r.within10_count, 3);
  EXPECT_DOUBLE_EQ(r.within10, 60.0);
  EXPECT_NE(format_result(r).find("within-10  60.00%"), std::string::npos) << format_result(r);
}

TEST(Eval, ScalesAndNegativeInvalid) {
  cv::Mat gt = u8(1, 4, {20, 20, 20, 40});
  cv::Mat est(1, 4, CV_16S);
  const short e[4] = {160, 176, -16, 336};
  for (int x = 0; x < 4; ++x) est.at<short>(0, x) = e[x];
  EvalOptions opt;
  opt.scale_estimate = 1.0 / 16;
  opt.scale_gt = 0.5;
  const EvalResult r = evaluate(est, gt, opt);
  EXPECT_DOUBLE_EQ(r.bad1, 25.0);
  EXPECT_DOUBLE_EQ(r.bad2, 25.0);
  EXPECT_DOUBLE_EQ(r.density, 75.0);
  // Without the negative rule, -16 is the estimate -1 px: 11 px off, still bad.
  opt.negative_estimate_invalid = false;
  const EvalResult q = evaluate(est, gt, opt);
  EXPECT_DOUBLE_EQ(q.density, 100.0);
  EXPECT_DOUBLE_EQ(q.bad1, 25.0);
}

TEST(Eval, FloatEstimateWithNanAndCustomInvalidGt) {
  cv::Mat gt(1, 3, CV_32F), est(1, 3, CV_32F);
  gt.at<float>(0, 0) = 5.0f;
  gt.at<float>(0, 1) = -1.0f;  // unknown in this GT
  gt.at<float>(0, 2) = 7.0f;
  est.at<float>(0, 0) = 6.5f;  // 1.5 px off: bad-1 only
  est.at<float>(0, 1) = 0.0f;
  est.at<float>(0, 2) = std::nanf("");
  EvalOptions opt;
  opt.invalid_gt = -1.0;
  const EvalResult r = evaluate(est, gt, opt);
  EXPECT_EQ(r.valid_gt, 2);
  EXPECT_DOUBLE_EQ(r.bad1, 100.0);
  EXPECT_DOUBLE_EQ(r.bad2, 50.0);
  EXPECT_DOUBLE_EQ(r.density, 50.0);
}

TEST(Eval, NoValidGroundTruthGivesZeros) {
  const EvalResult r = evaluate(u8(1, 2, {3, 4}), u8(1, 2, {0, 0}), EvalOptions{});
  EXPECT_EQ(r.valid_gt, 0);
  EXPECT_EQ(r.bad1, 0.0);
  EXPECT_EQ(r.density, 0.0);
}

TEST(Eval, RejectsMismatchedAndMultiChannelInputs) {
  EXPECT_THROW(evaluate(u8(1, 2, {1, 2}), u8(2, 1, {1, 2}), EvalOptions{}), std::invalid_argument);
  EXPECT_THROW(evaluate(cv::Mat(2, 2, CV_8UC3), u8(2, 2, {1, 1, 1, 1}), EvalOptions{}),
               std::invalid_argument);
}

TEST(Eval, ResizeGroundTruthKeepsUnknownPixelsUnblended) {
  const cv::Mat gt = u8(2, 4, {0, 100, 0, 100, 0, 100, 0, 100});
  const cv::Mat half = resize_ground_truth(gt, cv::Size(2, 1));
  for (int x = 0; x < 2; ++x) {
    const int v = half.at<std::uint8_t>(0, x);
    EXPECT_TRUE(v == 0 || v == 100) << v;
  }
}

TEST(EvalCli, PrintsFiguresAndRejectsBadInput) {
  const std::string dir = ::testing::TempDir();
  const std::string est = dir + "eval_est.png", gt = dir + "eval_gt.png";
  ASSERT_TRUE(cv::imwrite(gt, u8(2, 5, {10, 10, 10, 10, 0, 20, 20, 20, 20, 0})));
  ASSERT_TRUE(cv::imwrite(est, u8(2, 5, {10, 11, 12, 13, 99, 65, 20, 17, 65, 65})));
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run_eval_cli({"--disparity", est, "--gt", gt, "--invalid", "65"}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("bad-1  62.50%"), std::string::npos) << out;
  EXPECT_NE(out.find("bad-2  50.00%"), std::string::npos) << out;
  EXPECT_NE(out.find("density  75.00%"), std::string::npos) << out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_eval_cli({"--disparity", dir + "missing.png", "--gt", gt}), 2);
  // OpenCV's DICOM reader aborts on a corrupt header: such a file is not handed to it.
  const std::string dcm = dir + "scan.dcm";
  std::ofstream(dcm, std::ios::binary) << std::string(128, '\0') << "DICM" << std::string(16, '\xff');
  EXPECT_EQ(run_eval_cli({"--disparity", dcm, "--gt", gt}), 2);
  EXPECT_EQ(run_eval_cli({"--disparity", est, "--gt", gt, "--scale", "x"}), 2);
  EXPECT_EQ(run_eval_cli({"--bogus", "1"}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("cannot read image"), std::string::npos) << err;
  EXPECT_NE(err.find("cannot read image '" + dcm + "' (expected a PFM, PNG, JPEG, TIFF, BMP, WebP or PNM (P1-P6) file)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("--scale: 'x' is not a number"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown option '--bogus'"), std::string::npos) << err;
}

// Middlebury 2014 ground truth: PFM, bottom row first, inf where unknown.
void write_pfm(const std::string& path, int w, int h, const std::vector<float>& top_first, bool little_endian) {
  std::ofstream out(path, std::ios::binary);
  out << "Pf\n" << w << " " << h << "\n" << (little_endian ? "-1.0" : "1.0") << "\n";
  for (int y = h - 1; y >= 0; --y)
    for (int x = 0; x < w; ++x) {
      unsigned char b[4];
      std::memcpy(b, &top_first[std::size_t(y * w + x)], 4);  // this host is little-endian (x86-64)
      if (!little_endian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
      out.write(reinterpret_cast<const char*>(b), 4);
    }
}

TEST(Eval, NonFiniteGroundTruthIsUnknown) {
  const float inf = std::numeric_limits<float>::infinity();
  cv::Mat gt(1, 4, CV_32F), est(1, 4, CV_32F);
  const float g[] = {10.0f, inf, std::numeric_limits<float>::quiet_NaN(), -inf};
  const float e[] = {10.5f, 3.0f, 3.0f, 3.0f};
  for (int x = 0; x < 4; ++x) gt.at<float>(0, x) = g[x], est.at<float>(0, x) = e[x];
  const EvalResult r = evaluate(est, gt, EvalOptions{});
  EXPECT_EQ(r.valid_gt, 1) << "inf, NaN and -inf ground truth count as unknown";
  EXPECT_EQ(r.bad1_count, 0);
  est.at<float>(0, 0) = inf;
  EXPECT_EQ(evaluate(est, gt, EvalOptions{}).bad1_count, 1) << "a non-finite estimate is invalid";
}

TEST(EvalPfm, ReadsBothByteOrdersTopRowFirst) {
  const std::string dir = ::testing::TempDir();
  const std::vector<float> v = {1.5f, 2.0f, 3.25f, std::numeric_limits<float>::infinity(), 5.0f, 6.0f};
  for (bool le : {true, false}) {
    const std::string path = dir + (le ? "le.pfm" : "be.pfm");
    write_pfm(path, 3, 2, v, le);
    ASSERT_TRUE(is_pfm(path));
    const cv::Mat m = read_pfm(path);
    ASSERT_EQ(m.type(), CV_32F);
    ASSERT_EQ(m.size(), cv::Size(3, 2));
    for (int i = 0; i < 6; ++i) EXPECT_EQ(m.at<float>(i / 3, i % 3), v[std::size_t(i)]) << i << (le ? " le" : " be");
  }
}

TEST(EvalPfm, BadFilesSayWhatIsWrong) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "short.pfm";
  {
    std::ofstream out(path, std::ios::binary);
    out << "Pf\n4 4\n-1.0\n" << std::string(8, '\0');
  }
  try {
    read_pfm(path);
    FAIL() << "a truncated file was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the data ends before 4 rows of 4"), std::string::npos) << e.what();
  }
}

TEST(EvalCli, ReadsPfmGroundTruth) {
  const std::string dir = ::testing::TempDir();
  const std::string gt = dir + "gt.pfm", est = dir + "est_for_pfm.png";
  const float inf = std::numeric_limits<float>::infinity();
  write_pfm(gt, 4, 1, {10.0f, 20.0f, inf, 30.0f}, true);
  ASSERT_TRUE(cv::imwrite(est, u8(1, 4, {10, 25, 7, 30})));
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run_eval_cli({"--disparity", est, "--gt", gt}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  // 3 known pixels (inf is unknown); 25 vs 20 is bad: 1/3.
  EXPECT_NE(out.find("bad-1  33.33%"), std::string::npos) << out;
  EXPECT_NE(out.find("(3 valid-GT pixels)"), std::string::npos) << out;
}

}  // namespace
}  // namespace stereovp::eval
