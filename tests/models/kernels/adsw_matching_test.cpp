// ADSW matching against a naive reference written from the weight equations
// (real-valued weights 2^-(kL+kR), clamped coordinates, each candidate's
// normalised cost floor(256 sum wH / sum w)), on random records and on
// pre-processed Aloe crops; a known uniform shift is found; the streaming form
// equals the frame form.
#include "models/kernels/adsw_matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <random>

#include "tests/models/kernels/adsw_test_util.h"

namespace stereovp::kernels {
namespace {

struct Field {
  const RecordImage& img;
  int at(int x, int y, int shift_bits, int mask) const {
    const int v = img.at(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1));
    return (v >> shift_bits) & mask;
  }
  int seg(int x, int y) const { return at(x, y, 0, 15); }
  int census(int x, int y) const { return at(x, y, 4, 63); }
  int code(int x, int y) const { return at(x, y, 10, 3); }
};

// One direction: reference image `ref`, candidates at x + sign * d in `other`.
DisparityWordImage naive(const RecordImage& ref_img, const RecordImage& other_img, int sign, const AdswMatchingParams& p) {
  const Field ref{ref_img}, other{other_img};
  const int w = ref_img.width, R = p.size / 2, K = p.weight_limit;
  DisparityWordImage out(w, ref_img.height);
  for (int y = 0; y < ref_img.height; ++y)
    for (int x = 0; x < w; ++x) {
      const int code = std::min(ref.code(x, y), 2);
      const int r = std::max(1, R >> code);
      long best_cost = -1;
      int best_d = 0;
      for (int d = 0; d <= p.max_disparity; ++d) {
        const int xo = x + sign * d;
        if (xo < 0 || xo >= w) continue;
        double num = 0, den = 0;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int m = (std::abs(dx) + std::abs(dy)) >> p.spatial_shift;
            const int k_ref = std::min(K, std::abs(ref.seg(x + dx, y + dy) - ref.seg(x, y)) + m);
            const int k_other = std::min(K, std::abs(other.seg(xo + dx, y + dy) - other.seg(xo, y)) + m);
            const double weight = std::pow(2.0, -(k_ref + k_other));
            const int h = int(std::bitset<6>(unsigned(ref.census(x + dx, y + dy) ^ other.census(xo + dx, y + dy))).count());
            num += weight * h;
            den += weight;
          }
        const long cost = long(std::floor(256.0 * num / den));
        if (best_cost < 0 || cost < best_cost) {
          best_cost = cost;
          best_d = d;
        }
      }
      out.at(x, y) = static_cast<std::uint16_t>(best_d | ref.seg(x, y) << 8);
    }
  return out;
}

RecordImage random_records(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  RecordImage img(w, h);
  for (auto& r : img.pixels) r = static_cast<std::uint16_t>(rng() & 0xFFF);  // code 3 included: reads as 2
  return img;
}

AdswMatchingParams params(int size, int d, int k, int s) {
  AdswMatchingParams p;
  p.size = size;
  p.max_disparity = d;
  p.weight_limit = k;
  p.spatial_shift = s;
  return p;
}

void expect_naive(const RecordImage& l, const RecordImage& r, const AdswMatchingParams& p, const std::string& what) {
  const AdswDisparities got = adsw_match(l, r, p);
  EXPECT_EQ(got.left, naive(l, r, -1, p)) << what << ": left reference";
  EXPECT_EQ(got.right, naive(r, l, +1, p)) << what << ": right reference";
}

TEST(AdswMatching, EqualsNaiveReferenceOnRandomRecords) {
  unsigned seed = 11;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{23, 9}, {1, 1}, {4, 3}, {12, 1}}) {
    const RecordImage l = random_records(w, h, seed++), r = random_records(w, h, seed++);
    for (const auto& p : {params(7, 6, 3, 2), params(3, 0, 1, 0), params(9, 15, 6, 4), params(5, 30, 2, 1)})
      expect_naive(l, r, p, std::to_string(w) + "x" + std::to_string(h) + " window " + std::to_string(p.size));
  }
}

TEST(AdswMatching, EqualsNaiveReferenceOnPreprocessedAloe) {
  const test::AloeRecords aloe = test::aloe_records(cv::Rect(150, 120, 64, 24));
  ASSERT_FALSE(aloe.left.empty()) << "opencv-doc's Aloe is missing";
  const RecordImage &l = aloe.left, &r = aloe.right;
  expect_naive(l, r, params(11, 24, 3, 2), "Aloe 385x333 crop");
}

TEST(AdswMatching, FindsAUniformShift) {
  // The right view is the left one moved 5 pixels to the left: every left
  // pixel with x >= 5 + the window's reach has its exact match at d = 5
  // (cost 0); a random texture has no other zero-cost candidate.
  const Image8 left = test::random_image(80, 20, 7);
  Image8 right(80, 20);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 80; ++x) right.at(x, y) = left.at(std::min(x + 5, 79), y);
  const AdswDisparities d = adsw_match(adsw_preprocess(left, {}), adsw_preprocess(right, {}), params(11, 16, 3, 2));
  for (int y = 5; y < 15; ++y)
    for (int x = 16; x < 64; ++x) {
      EXPECT_EQ(d.left.at(x, y) & 0xFF, 5) << x << "," << y;
      EXPECT_EQ(d.right.at(x - 5, y) & 0xFF, 5) << x - 5 << "," << y;
    }
}

TEST(AdswMatching, StreamEqualsFrame) {
  unsigned seed = 70;
  const AdswMatchingParams p = params(5, 7, 3, 1);
  for (auto [w, h] : test::stream_sizes()) {
    const RecordImage l = random_records(w, h, seed++), r = random_records(w, h, seed++);
    Image<std::uint32_t> packed(w, h);
    for (std::size_t i = 0; i < packed.pixels.size(); ++i) packed.pixels[i] = l.pixels[i] | std::uint32_t(r.pixels[i]) << 16;
    const AdswDisparities frame = adsw_match(l, r, p);
    AdswMatchingStream stream(p, w);
    for (int pass = 0; pass < 2; ++pass) {
      const Image<std::uint32_t> both = test::run_stream<std::uint32_t>(stream, packed);
      for (std::size_t i = 0; i < both.pixels.size(); ++i) {
        ASSERT_EQ(both.pixels[i] & 0xFFFF, frame.left.pixels[i]) << w << "x" << h;
        ASSERT_EQ(both.pixels[i] >> 16, frame.right.pixels[i]) << w << "x" << h;
      }
    }
  }
}

TEST(AdswMatching, RejectsParametersOutOfRange) {
  const RecordImage r = random_records(8, 8, 1);
  EXPECT_THROW(adsw_match(r, r, params(4, 8, 3, 2)), std::invalid_argument);
  EXPECT_THROW(adsw_match(r, r, params(7, 255, 3, 2)), std::invalid_argument);
  EXPECT_THROW(adsw_match(r, r, params(7, 8, 0, 2)), std::invalid_argument);
  EXPECT_THROW(adsw_match(r, r, params(7, 8, 3, 5)), std::invalid_argument);
  EXPECT_THROW(adsw_match(r, random_records(8, 7, 1), params(7, 8, 3, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
