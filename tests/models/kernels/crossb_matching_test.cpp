// Cross-based matching against a naive reference written from seed 003's
// cost (1) and the vertical-first cross-based region (pixel by pixel arms,
// the region's sum term by term, clamped coordinates), on random records and
// on pre-processed Aloe crops; a known uniform shift is found; the tophat
// weight changes the result; the streaming form equals the frame form.
#include "models/kernels/crossb_matching.h"

#include <gtest/gtest.h>

#include <bitset>
#include <random>

#include "tests/models/kernels/crossb_test_util.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

std::uint32_t rec(const CrossRecordImage& img, int x, int y) {
  return img.at(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1));
}

int ham(int a, int b) { return int(std::bitset<6>(unsigned(a ^ b)).count()); }

CrossDisparityImage naive(const CrossRecordImage& ref, const CrossRecordImage& other, int sign,
                          const CrossbMatchingParams& p) {
  const test::Luma y{[&](int x, int yy) { return crossb::luminance(ref.at(x, yy)); }, ref.width, ref.height};
  CrossDisparityImage out(ref.width, ref.height);
  for (int py = 0; py < ref.height; ++py)
    for (int px = 0; px < ref.width; ++px) {
      long best = -1;
      int best_d = 0;
      for (int d = 0; d <= p.max_disparity; ++d) {
        if (px + sign * d < 0 || px + sign * d >= ref.width) continue;
        const long cost = test::naive_region_sum(y, px, py, p.max_arm, p.tau, [&](int qx, int qy) {
          const std::uint32_t a = rec(ref, qx, qy), b = rec(other, qx + sign * d, qy);
          return long(ham(crossb::census(a), crossb::census(b)) +
                      p.tophat_weight * ham(crossb::tophat_census(a), crossb::tophat_census(b)));
        });
        if (best < 0 || cost < best) {
          best = cost;
          best_d = d;
        }
      }
      out.at(px, py) = static_cast<std::uint16_t>(best_d | crossb::luminance(ref.at(px, py)) << 8);
    }
  return out;
}

CrossRecordImage random_records(int w, int h, unsigned seed, int luma_levels) {
  // Few luminance levels, so arms of every length occur.
  std::mt19937 rng(seed);
  CrossRecordImage img(w, h);
  for (auto& r : img.pixels) r = crossb::record(int(rng() % luma_levels) * 16, int(rng() & 63), int(rng() & 63));
  return img;
}

CrossbMatchingParams params(int arm, int d, int tau, int weight) {
  CrossbMatchingParams p = CrossbMatchingParams::with_arm(arm);
  p.max_disparity = d;
  p.tau = tau;
  p.tophat_weight = weight;
  return p;
}

void expect_naive(const CrossRecordImage& l, const CrossRecordImage& r, const CrossbMatchingParams& p,
                  const std::string& what) {
  const CrossDisparities got = crossb_match(l, r, p);
  EXPECT_EQ(got.left, naive(l, r, -1, p)) << what << ": left reference";
  EXPECT_EQ(got.right, naive(r, l, +1, p)) << what << ": right reference";
}

TEST(CrossbMatching, EqualsNaiveReferenceOnRandomRecords) {
  unsigned seed = 5;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{23, 11}, {1, 1}, {4, 3}, {14, 1}}) {
    const CrossRecordImage l = random_records(w, h, seed++, 3), r = random_records(w, h, seed++, 3);
    for (const auto& p : {params(3, 6, 16, 1), params(1, 0, 1, 0), params(5, 12, 33, 3), params(2, 25, 255, 2)})
      expect_naive(l, r, p, std::to_string(w) + "x" + std::to_string(h) + " arm " + std::to_string(p.max_arm));
  }
}

TEST(CrossbMatching, EqualsNaiveReferenceOnPreprocessedAloe) {
  const cv::Mat l = test::load_aloe("aloeL.jpg"), r = test::load_aloe("aloeR.jpg");
  ASSERT_FALSE(l.empty() || r.empty()) << "opencv-doc's Aloe is missing";
  cv::Mat ls, rs;
  cv::resize(l, ls, cv::Size(385, 333), 0, 0, cv::INTER_AREA);
  cv::resize(r, rs, cv::Size(385, 333), 0, 0, cv::INTER_AREA);
  const cv::Rect crop(150, 120, 56, 20);
  const CrossRecordImage lr = crossb_preprocess(test::from_mat(ls(crop).clone()), {});
  const CrossRecordImage rr = crossb_preprocess(test::from_mat(rs(crop).clone()), {});
  expect_naive(lr, rr, params(7, 24, 20, 1), "Aloe 385x333 crop");
}

TEST(CrossbMatching, FindsAUniformShift) {
  // The right view is the left one moved 5 pixels to the left: every left
  // pixel whose region stays clear of the borders has a zero-cost match at
  // d = 5; a random texture has no other.
  const Image8 left = test::random_image(80, 40, 7);
  Image8 right(80, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 80; ++x) right.at(x, y) = left.at(std::min(x + 5, 79), y);
  const CrossbPreprocessParams pre;
  const CrossDisparities d = crossb_match(crossb_preprocess(left, pre), crossb_preprocess(right, pre), params(5, 16, 20, 1));
  for (int y = 18; y < 22; ++y)
    for (int x = 16; x < 64; ++x) {
      EXPECT_EQ(d.left.at(x, y) & 0xFF, 5) << x << "," << y;
      EXPECT_EQ(d.right.at(x - 5, y) & 0xFF, 5) << x - 5 << "," << y;
    }
}

TEST(CrossbMatching, TheTophatTermChangesTheCost) {
  // Same census codes, different tophat codes: with weight 0 both
  // candidates tie and d = 0 wins; with weight 1 the tophat decides.
  CrossRecordImage l(12, 5), r(12, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 12; ++x) {
      l.at(x, y) = crossb::record(100, 0, (x * 7 + y) & 63);
      r.at(x, y) = crossb::record(100, 0, x + 1 < 12 ? ((x + 1) * 7 + y) & 63 : 0);
    }
  EXPECT_EQ(crossb_match(l, r, params(1, 1, 1, 0)).left.at(6, 2) & 0xFF, 0);
  EXPECT_EQ(crossb_match(l, r, params(1, 1, 1, 1)).left.at(6, 2) & 0xFF, 1);
}

TEST(CrossbMatching, StreamEqualsFrame) {
  unsigned seed = 70;
  const CrossbMatchingParams p = params(3, 7, 30, 1);
  for (auto [w, h] : test::stream_sizes()) {
    const CrossRecordImage l = random_records(w, h, seed++, 4), r = random_records(w, h, seed++, 4);
    Image<std::uint64_t> packed(w, h);
    for (std::size_t i = 0; i < packed.pixels.size(); ++i) packed.pixels[i] = l.pixels[i] | std::uint64_t(r.pixels[i]) << 32;
    const CrossDisparities frame = crossb_match(l, r, p);
    CrossbMatchingStream stream(p, w);
    for (int pass = 0; pass < 2; ++pass) {
      const Image<std::uint32_t> both = test::run_stream<std::uint32_t>(stream, packed);
      for (std::size_t i = 0; i < both.pixels.size(); ++i) {
        ASSERT_EQ(both.pixels[i] & 0xFFFF, frame.left.pixels[i]) << w << "x" << h;
        ASSERT_EQ(both.pixels[i] >> 16, frame.right.pixels[i]) << w << "x" << h;
      }
    }
  }
}

TEST(CrossbMatching, RejectsParametersOutOfRange) {
  const CrossRecordImage r = random_records(8, 8, 1, 4);
  EXPECT_THROW(crossb_match(r, r, params(0, 8, 20, 1)), std::invalid_argument);
  EXPECT_THROW(crossb_match(r, r, params(32, 8, 20, 1)), std::invalid_argument);
  EXPECT_THROW(crossb_match(r, r, params(3, 255, 20, 1)), std::invalid_argument);
  EXPECT_THROW(crossb_match(r, r, params(3, 8, 0, 1)), std::invalid_argument);
  EXPECT_THROW(crossb_match(r, r, params(3, 8, 20, 4)), std::invalid_argument);
  CrossbMatchingParams wrong = params(3, 8, 20, 1);
  wrong.size = 5;
  EXPECT_THROW(crossb_match(r, r, wrong), std::invalid_argument);
  EXPECT_THROW(crossb_match(r, random_records(8, 7, 1, 4), params(3, 8, 20, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
