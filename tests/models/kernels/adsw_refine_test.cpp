// ADSW refinement against a naive reference written from the three steps'
// definitions (per pixel, per window column, no prefix sums), on random maps
// and on the matched Aloe crop; hand-made cases show the vote removing an
// outlier and the inpainting taking the background; stream equals frame.
#include "models/kernels/adsw_refine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/models/kernels/adsw_test_util.h"

namespace stereovp::kernels {
namespace {

Image8 naive(const DisparityWordImage& l, const DisparityWordImage& r, const AdswRefineParams& p) {
  const int w = l.width, h = l.height, half = p.size / 2;
  Image<int> valid_d(w, h, -1);  // consistent disparity or -1
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = l.at(x, y) & 0xFF;
      if (d > p.max_disparity || x - d < 0) continue;
      const int dr = r.at(x - d, y) & 0xFF;
      const int sl = l.at(x, y) >> 8 & 0xF, sr = r.at(x - d, y) >> 8 & 0xF;
      if (std::abs(d - dr) < p.delta && std::abs(sl - sr) <= p.seg_tolerance) valid_d.at(x, y) = d;
    }
  Image<int> voted(w, h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int total = 0, weighted[8] = {};
      for (int c = x - half; c <= x + half; ++c) {
        if (c < 0 || c >= w) continue;
        int n = 0, ones[8] = {};
        for (int yy = y - half; yy <= y + half; ++yy) {
          if (yy < 0 || yy >= h || valid_d.at(c, yy) < 0) continue;
          ++n;
          for (int b = 0; b < 8; ++b) ones[b] += valid_d.at(c, yy) >> b & 1;
        }
        total += n;
        for (int b = 0; b < 8; ++b)
          if (ones[b] * 2 > n) weighted[b] += n;
      }
      if (total < p.min_votes) continue;
      int d = 0;
      for (int b = 0; b < 8; ++b)
        if (weighted[b] * 2 > total) d |= 1 << b;
      voted.at(x, y) = d;
    }
  Image8 out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int v = voted.at(x, y);
      if (v < 0) {
        int left = -1, right = -1;
        for (int i = x - 1; i >= 0 && left < 0; --i) left = voted.at(i, y);
        for (int i = x + 1; i < w && right < 0; ++i) right = voted.at(i, y);
        v = left < 0 ? right : (right < 0 ? left : std::min(left, right));
      }
      out.at(x, y) = static_cast<std::uint8_t>(std::max(v, 0));
    }
  return out;
}

DisparityWordImage random_words(int w, int h, unsigned seed, int max_d) {
  std::mt19937 rng(seed);
  DisparityWordImage img(w, h);
  // Few distinct disparities and segments, so that many pixels pass the check.
  for (auto& v : img.pixels) v = static_cast<std::uint16_t>((rng() % 4 * (max_d / 4) + 1) | (rng() % 3) << 8);
  return img;
}

AdswRefineParams params(int size, int d, int delta, int tol, int min_votes) {
  AdswRefineParams p;
  p.size = size;
  p.max_disparity = d;
  p.delta = delta;
  p.seg_tolerance = tol;
  p.min_votes = min_votes;
  return p;
}

TEST(AdswRefine, EqualsNaiveReferenceOnRandomMaps) {
  unsigned seed = 21;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{41, 30}, {1, 1}, {3, 40}, {50, 2}}) {
    const DisparityWordImage l = random_words(w, h, seed++, 12), r = random_words(w, h, seed++, 12);
    for (const auto& p : {params(25, 12, 2, 1, 1), params(3, 12, 1, 0, 1), params(7, 8, 4, 2, 10), params(25, 12, 2, 1, 200)})
      EXPECT_EQ(adsw_refine(l, r, p), naive(l, r, p)) << w << "x" << h << " vote " << p.size;
  }
}

TEST(AdswRefine, EqualsNaiveReferenceOnMatchedAloe) {
  const test::AloeRecords aloe = test::aloe_records(cv::Rect(120, 100, 96, 40));
  ASSERT_FALSE(aloe.left.empty()) << "opencv-doc's Aloe is missing";
  AdswMatchingParams mp;
  mp.max_disparity = 32;
  const AdswDisparities m = adsw_match(aloe.left, aloe.right, mp);
  const AdswRefineParams p = params(25, 32, 2, 1, 1);
  EXPECT_EQ(adsw_refine(m.left, m.right, p), naive(m.left, m.right, p));
}

DisparityWordImage constant(int w, int h, int d) { return DisparityWordImage(w, h, static_cast<std::uint16_t>(d)); }

TEST(AdswRefine, VotingRemovesAnOutlierAndInpaintingTakesTheBackground) {
  // Both maps 6 everywhere (consistent), one outlier 9 in the left map whose
  // partner x - 9 reads 6: inconsistent, and the vote of its 5x5 window is 6.
  DisparityWordImage l = constant(30, 12, 6), r = constant(30, 12, 6);
  l.at(15, 6) = 9;
  const Image8 out = adsw_refine(l, r, params(5, 16, 1, 0, 1));
  EXPECT_EQ(out.at(15, 6), 6);
  EXPECT_EQ(out, Image8(30, 12, 6));
  // A band of columns 10..19 at 12 (inconsistent: the right map says 6 there)
  // between a left part at 6 and a right part at 3 that is consistent: with a
  // 3x3 vote the band stays invalid inside and is filled with the smaller
  // neighbour, 3, the background.
  DisparityWordImage l2 = constant(40, 8, 6), r2 = constant(40, 8, 6);
  for (int y = 0; y < 8; ++y)
    for (int x = 10; x < 40; ++x) l2.at(x, y) = x < 20 ? 12 : 3;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 40; ++x) r2.at(x, y) = x >= 17 ? 3 : 6;
  const Image8 out2 = adsw_refine(l2, r2, params(3, 16, 1, 0, 1));
  for (int y = 0; y < 8; ++y) {
    EXPECT_EQ(out2.at(5, y), 6);
    EXPECT_EQ(out2.at(15, y), 3) << "inpainted from the smaller side";
    EXPECT_EQ(out2.at(30, y), 3);
  }
}

TEST(AdswRefine, StreamEqualsFrame) {
  unsigned seed = 90;
  const AdswRefineParams p = params(7, 12, 2, 1, 3);
  for (auto [w, h] : test::stream_sizes()) {
    const DisparityWordImage l = random_words(w, h, seed++, 12), r = random_words(w, h, seed++, 12);
    AdswRefineStream stream(p, w);
    for (int pass = 0; pass < 2; ++pass) {
      Image8 got(w, h);
      int y = 0;
      for (int row = 0; row < h; ++row)
        if (const std::uint8_t* line = stream.push(l.row(row), r.row(row))) std::copy(line, line + w, got.row(y++));
      while (const std::uint8_t* line = stream.flush()) std::copy(line, line + w, got.row(y++));
      ASSERT_EQ(y, h);
      EXPECT_EQ(got, adsw_refine(l, r, p)) << w << "x" << h;
    }
  }
}

TEST(AdswRefine, RejectsParametersOutOfRange) {
  const DisparityWordImage m = constant(8, 8, 1);
  EXPECT_THROW(adsw_refine(m, m, params(4, 16, 1, 0, 1)), std::invalid_argument);
  EXPECT_THROW(adsw_refine(m, m, params(5, 16, 0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(adsw_refine(m, m, params(5, 16, 1, 16, 1)), std::invalid_argument);
  EXPECT_THROW(adsw_refine(m, m, params(5, 16, 1, 0, 26)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
