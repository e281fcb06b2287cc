#include "models/kernels/mean_filter.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::random_image;

// The multiply-shift must equal round-to-nearest division for every sum the
// window can produce, for every supported window size.
TEST(MeanDivider, EqualsRoundedDivisionForAllSums) {
  for (int k = 1; k <= 15; k += 2) {
    const MeanDivider div = mean_divider(k);
    const std::uint64_t kk = static_cast<std::uint64_t>(k) * k;
    for (std::uint64_t sum = 0; sum <= 255 * kk; ++sum) {
      const std::uint64_t expected = (2 * sum + kk) / (2 * kk);  // floor(sum/kk + 1/2)
      // The 32-bit product must not overflow either.
      ASSERT_LT((sum + div.rounding) * std::uint64_t{div.multiplier}, std::uint64_t{1} << 32);
      ASSERT_EQ(div.apply(static_cast<std::uint32_t>(sum)), expected)
          << "k=" << k << " sum=" << sum;
    }
  }
}

// Independent reference: OpenCV's unnormalised box filter with replicated
// borders gives the window sums; the test divides with rounding itself.
Image8 reference_mean(const Image8& in, int k) {
  cv::Mat sums;
  cv::boxFilter(test::to_mat(in), sums, CV_32S, cv::Size(k, k), cv::Point(-1, -1), false,
                cv::BORDER_REPLICATE);
  Image8 out(in.width, in.height);
  const int kk = k * k;
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      const int s = sums.at<int>(y, x);
      out.at(x, y) = static_cast<std::uint8_t>(s / kk + (2 * (s % kk) > kk ? 1 : 0));
    }
  }
  return out;
}

TEST(MeanFilter, MatchesOpenCvBoxFilterOnRandomImages) {
  for (int k : {1, 3, 5, 7, 15}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const Image8 in = random_image(41 + seed, 29, seed);
      EXPECT_EQ(mean_filter(in, MeanParams{k}), reference_mean(in, k)) << "k=" << k;
    }
  }
}

TEST(MeanFilter, MatchesOpenCvBoxFilterOnAloe) {
  const Image8 in = test::aloe_crop(400, 300, 160, 120);
  if (in.empty()) GTEST_SKIP() << "opencv-doc Aloe images not installed";
  for (int k : {3, 5}) EXPECT_EQ(mean_filter(in, MeanParams{k}), reference_mean(in, k));
}

TEST(MeanFilter, ConstantImageStaysConstantAndExtremesRound) {
  EXPECT_EQ(mean_filter(Image8(9, 7, 200), MeanParams{3}), Image8(9, 7, 200));
  // One 255 among eight 0s: 255/9 = 28.33 -> 28; five 255s: 141.67 -> 142.
  Image8 in(3, 3, 0);
  in.at(1, 1) = 255;
  EXPECT_EQ(mean_filter(in, MeanParams{3}).at(1, 1), 28);
  for (int x = 0; x < 3; ++x) in.at(x, 0) = 255;
  in.at(0, 1) = 255;
  EXPECT_EQ(mean_filter(in, MeanParams{3}).at(1, 1), 142);
}

TEST(MeanFilter, StreamEqualsFrame) {
  for (int k : {1, 3, 5, 7}) {
    for (auto [w, h] : test::stream_sizes()) {
      const Image8 in = random_image(w, h, 7u + w * h);
      MeanFilterStream stream(MeanParams{k}, w);
      const Image8 frame = mean_filter(in, MeanParams{k});
      EXPECT_EQ(test::run_stream<std::uint8_t>(stream, in), frame)
          << "k=" << k << " " << w << "x" << h;
      // The stream re-arms after flush: a second frame gives the same result.
      EXPECT_EQ(test::run_stream<std::uint8_t>(stream, in), frame);
    }
  }
}

TEST(MeanFilter, RejectsEvenAndOversizedWindows) {
  EXPECT_THROW(mean_filter(Image8(4, 4), MeanParams{4}), std::invalid_argument);
  EXPECT_THROW(MeanFilterStream(MeanParams{17}, 8), std::invalid_argument);
  try {
    MeanParams{2}.validate();
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "mean filter: window size 2 must be odd and in 1..15");
  }
}

}  // namespace
}  // namespace stereovp::kernels
