// Cross-based pre-processing: the tophat against OpenCV's
// morphologyEx(MORPH_TOPHAT) with the same vertical line element (on the
// image padded by replication, the model's border rule), and the records
// against a naive reference written from the definitions (erosion, dilation,
// tophat and both mini-census codes, clamped coordinates), on random images
// and Aloe crops; the streaming form equals the frame form.
#include "models/kernels/crossb_preprocess.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

// OpenCV's tophat of rows top - pad .. bottom + pad of the replicated image.
cv::Mat opencv_tophat(const Image8& img, int r, int pad) {
  cv::Mat padded, out;
  cv::copyMakeBorder(test::to_mat(img), padded, pad + 2 * r, pad + 2 * r, 0, 0, cv::BORDER_REPLICATE);
  const cv::Mat line = cv::Mat::ones(2 * r + 1, 1, CV_8U);
  cv::morphologyEx(padded, out, cv::MORPH_TOPHAT, line);
  return out(cv::Rect(0, 2 * r, img.width, img.height + 2 * pad)).clone();
}

// T of the replicated image at any row, from the definitions.
int naive_tophat(const Image8& img, int x, int y, int r) {
  const auto Y = [&](int yy) { return int(img.at(std::clamp(x, 0, img.width - 1), std::clamp(yy, 0, img.height - 1))); };
  int opened = 0;
  for (int j = -r; j <= r; ++j) {
    int eroded = 255;
    for (int k = -r; k <= r; ++k) eroded = std::min(eroded, Y(y + j + k));
    opened = std::max(opened, eroded);
  }
  return Y(y) - opened;
}

CrossRecordImage naive_records(const Image8& img, int r) {
  CrossRecordImage out(img.width, img.height);
  const auto Y = [&](int x, int y) {
    return int(img.at(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1)));
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      int f = 0, g = 0;
      for (int i = 0; i < 6; ++i) {
        const int dx = crossb::kCensusOffsets[i][0], dy = crossb::kCensusOffsets[i][1];
        f |= (Y(x + dx, y + dy) < Y(x, y)) << i;
        g |= (naive_tophat(img, x + dx, y + dy, r) < naive_tophat(img, x, y, r)) << i;
      }
      out.at(x, y) = crossb::record(Y(x, y), f, g);
    }
  return out;
}

TEST(CrossbPreprocess, TophatEqualsOpenCVMorphologyEx) {
  unsigned seed = 3;
  for (int r : {1, 3, 7}) {
    for (auto [w, h] : std::vector<std::pair<int, int>>{{31, 17}, {1, 1}, {5, 2}, {9, 40}}) {
      const Image8 img = test::random_image(w, h, seed++);
      const cv::Mat expected = opencv_tophat(img, r, 0);
      EXPECT_EQ(cv::norm(test::to_mat(crossb_tophat(img, r)), expected, cv::NORM_INF), 0.0)
          << w << "x" << h << " radius " << r;
    }
  }
  const Image8 aloe = test::aloe_crop(200, 150, 96, 64);
  ASSERT_FALSE(aloe.pixels.empty()) << "opencv-doc's Aloe is missing";
  EXPECT_EQ(cv::norm(test::to_mat(crossb_tophat(aloe, 3)), opencv_tophat(aloe, 3, 0), cv::NORM_INF), 0.0);
}

TEST(CrossbPreprocess, NaiveTophatEqualsOpenCVBeyondTheImage) {
  // The census reads T two rows outside the image: that T is the replicated image's.
  const Image8 img = test::random_image(12, 9, 41);
  const cv::Mat expected = opencv_tophat(img, 3, 2);
  for (int y = -2; y < img.height + 2; ++y)
    for (int x = 0; x < img.width; ++x)
      ASSERT_EQ(naive_tophat(img, x, y, 3), expected.at<std::uint8_t>(y + 2, x)) << x << "," << y;
}

TEST(CrossbPreprocess, RecordsEqualNaiveReference) {
  unsigned seed = 17;
  for (int r : {1, 3, 5}) {
    for (auto [w, h] : std::vector<std::pair<int, int>>{{23, 19}, {1, 1}, {4, 3}, {40, 2}}) {
      const Image8 img = test::random_image(w, h, seed++);
      EXPECT_EQ(crossb_preprocess(img, CrossbPreprocessParams::with_radius(r)), naive_records(img, r))
          << w << "x" << h << " radius " << r;
    }
  }
  const Image8 aloe = test::aloe_crop(120, 200, 80, 40);
  ASSERT_FALSE(aloe.pixels.empty()) << "opencv-doc's Aloe is missing";
  EXPECT_EQ(crossb_preprocess(aloe, {}), naive_records(aloe, 3));
}

TEST(CrossbPreprocess, StreamEqualsFrame) {
  unsigned seed = 90;
  const CrossbPreprocessParams p = CrossbPreprocessParams::with_radius(2);
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 img = test::random_image(w, h, seed++);
    CrossbPreprocessStream stream(p, w);
    for (int pass = 0; pass < 2; ++pass)
      EXPECT_EQ(test::run_stream<std::uint32_t>(stream, img), crossb_preprocess(img, p)) << w << "x" << h;
  }
}

TEST(CrossbPreprocess, RejectsParametersOutOfRange) {
  const Image8 img = test::random_image(8, 8, 1);
  EXPECT_THROW(crossb_preprocess(img, CrossbPreprocessParams::with_radius(0)), std::invalid_argument);
  EXPECT_THROW(crossb_preprocess(img, CrossbPreprocessParams::with_radius(8)), std::invalid_argument);
  CrossbPreprocessParams wrong;
  wrong.size = 13;
  EXPECT_THROW(crossb_preprocess(img, wrong), std::invalid_argument);
  EXPECT_THROW(crossb_tophat(img, 0), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
