#include "models/kernels/median_filter.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::random_image;

// Reference: gather the clamped window, std::sort it, take the middle.
Image8 reference_median(const Image8& in, int k) {
  const int r = k / 2;
  Image8 out(in.width, in.height);
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      std::vector<std::uint8_t> v;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = std::clamp(x + dx, 0, in.width - 1);
          const int yy = std::clamp(y + dy, 0, in.height - 1);
          v.push_back(in.at(xx, yy));
        }
      }
      std::sort(v.begin(), v.end());
      out.at(x, y) = v[v.size() / 2];
    }
  }
  return out;
}

TEST(MedianFilter, MatchesSortReference) {
  for (int k : {1, 3, 5, 7}) {
    for (unsigned seed : {1u, 2u}) {
      // Disparity-like values 0..65 (65 = invalid for D = 64) with many ties.
      const Image8 in = random_image(37, 23, seed + 10 * k, 0, 65);
      EXPECT_EQ(median_filter(in, MedianParams{k}), reference_median(in, k)) << "k=" << k;
    }
  }
}

TEST(MedianFilter, MatchesOpenCvMedianBlur) {
  // cv::medianBlur replicates the border, like our kernel.
  for (int k : {3, 5, 7}) {
    const Image8 in = random_image(64, 33, 99u + k);
    cv::Mat ref;
    cv::medianBlur(test::to_mat(in), ref, k);
    EXPECT_EQ(median_filter(in, MedianParams{k}), test::from_mat(ref)) << "k=" << k;
  }
  const Image8 aloe = test::aloe_crop(300, 200, 150, 100);
  if (aloe.empty()) GTEST_SKIP() << "opencv-doc Aloe images not installed";
  cv::Mat ref;
  cv::medianBlur(test::to_mat(aloe), ref, 3);
  EXPECT_EQ(median_filter(aloe, MedianParams{3}), test::from_mat(ref));
}

TEST(MedianFilter, RemovesIsolatedOutlierKeepsEdges) {
  Image8 in(5, 5, 10);
  in.at(2, 2) = 65;
  EXPECT_EQ(median_filter(in, MedianParams{3}), Image8(5, 5, 10));
  Image8 step(6, 4, 0);
  for (int y = 0; y < 4; ++y) {
    for (int x = 3; x < 6; ++x) step.at(x, y) = 40;
  }
  EXPECT_EQ(median_filter(step, MedianParams{3}), step);
}

TEST(MedianFilter, StreamEqualsFrame) {
  for (int k : {1, 3, 5, 7}) {
    for (auto [w, h] : test::stream_sizes()) {
      const Image8 in = random_image(w, h, 3u * w + h, 0, 65);
      MedianFilterStream stream(MedianParams{k}, w);
      EXPECT_EQ(test::run_stream<std::uint8_t>(stream, in), median_filter(in, MedianParams{k}))
          << "k=" << k << " " << w << "x" << h;
    }
  }
}

TEST(MedianFilter, RejectsBadWindows) {
  EXPECT_THROW(median_filter(Image8(4, 4), MedianParams{2}), std::invalid_argument);
  EXPECT_THROW(MedianFilterStream(MedianParams{9}, 4), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
