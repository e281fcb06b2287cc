#include "models/kernels/correlation.h"

#include <algorithm>
#include <bitset>
#include <random>

#include <gtest/gtest.h>

#include "models/kernels/census.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

int hamming(std::uint64_t a, std::uint64_t b) {
  return static_cast<int>(std::bitset<64>(a ^ b).count());
}

// Reference: list every in-image candidate with its cost, then pick the
// lowest cost and, among equals, the lowest disparity via std::min_element on
// (cost, d) pairs.
DisparityPair reference_correlate(const CensusImage& l, const CensusImage& r, int dmax) {
  DisparityPair out{Image8(l.width, l.height), Image8(l.width, l.height)};
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      std::vector<std::pair<int, int>> lr, rl;
      for (int d = 0; d <= dmax; ++d) {
        if (x - d >= 0) lr.emplace_back(hamming(l.at(x, y), r.at(x - d, y)), d);
        if (x + d < l.width) rl.emplace_back(hamming(r.at(x, y), l.at(x + d, y)), d);
      }
      out.left_to_right.at(x, y) =
          static_cast<std::uint8_t>(std::min_element(lr.begin(), lr.end())->second);
      out.right_to_left.at(x, y) =
          static_cast<std::uint8_t>(std::min_element(rl.begin(), rl.end())->second);
    }
  }
  return out;
}

CensusImage random_codes(int w, int h, unsigned seed, std::uint64_t mask) {
  std::mt19937_64 rng(seed);
  CensusImage img(w, h);
  for (auto& c : img.pixels) c = rng() & mask;
  return img;
}

void expect_same(const DisparityPair& a, const DisparityPair& b, const std::string& what) {
  EXPECT_EQ(a.left_to_right, b.left_to_right) << what << ": left-to-right";
  EXPECT_EQ(a.right_to_left, b.right_to_left) << what << ": right-to-left";
}

TEST(Correlation, MatchesReferenceOnRandomCodes) {
  // 48-bit codes give mostly unique minima; 3-bit codes give ties everywhere.
  for (std::uint64_t mask : {(std::uint64_t{1} << 48) - 1, std::uint64_t{7}}) {
    for (int dmax : {0, 1, 5, 16, 64}) {
      const CensusImage l = random_codes(45, 7, 100 + dmax, mask);
      const CensusImage r = random_codes(45, 7, 200 + dmax, mask);
      expect_same(correlate(l, r, CorrelationParams{dmax}), reference_correlate(l, r, dmax),
                  "D=" + std::to_string(dmax) + " mask=" + std::to_string(mask));
    }
  }
}

TEST(Correlation, EveryInstructionSetGivesTheSameResult) {
  const CensusImage l = random_codes(77, 5, 31, (std::uint64_t{1} << 48) - 1);
  const CensusImage r = random_codes(77, 5, 32, (std::uint64_t{1} << 48) - 1);
  const CensusImage lt = random_codes(77, 5, 33, 3), rt = random_codes(77, 5, 34, 3);  // ties
  int tested = 0;
  for (CorrelationIsa isa :
       {CorrelationIsa::Generic, CorrelationIsa::Avx2, CorrelationIsa::Avx512Popcnt}) {
    if (!correlation_isa_supported(isa)) continue;
    ++tested;
    const std::string name = "isa " + std::to_string(static_cast<int>(isa));
    expect_same(correlate(l, r, CorrelationParams{64}, isa), reference_correlate(l, r, 64), name);
    expect_same(correlate(lt, rt, CorrelationParams{20}, isa), reference_correlate(lt, rt, 20),
                name);
  }
  EXPECT_GE(tested, 1);
}

TEST(Correlation, TiesGoToSmallestDisparityAndEdgesSkipCandidates) {
  // All codes equal: every candidate costs 0, so d = 0 everywhere.
  const CensusImage flat(20, 2, 0x5);
  const DisparityPair p = correlate(flat, flat, CorrelationParams{8});
  EXPECT_EQ(p.left_to_right, Image8(20, 2, 0));
  EXPECT_EQ(p.right_to_left, Image8(20, 2, 0));
  // A unique feature at left x=3 and right x=0: true disparity 3. Left pixels
  // x<3 cannot look 3 to the left; the result never exceeds x.
  CensusImage l(10, 1, 0), r(10, 1, 0);
  l.at(3, 0) = 0xFFFF;
  r.at(0, 0) = 0xFFFF;
  const DisparityPair q = correlate(l, r, CorrelationParams{5});
  EXPECT_EQ(q.left_to_right.at(3, 0), 3);
  EXPECT_EQ(q.right_to_left.at(0, 0), 3);
  for (int x = 0; x < 10; ++x) EXPECT_LE(q.left_to_right.at(x, 0), x);
  for (int x = 0; x < 10; ++x) EXPECT_LE(q.right_to_left.at(x, 0), 9 - x);
}

TEST(Correlation, RecoversAShiftOfAloeTexture) {
  const cv::Mat aloe = test::load_aloe("aloeL.jpg");
  if (aloe.empty()) GTEST_SKIP() << "opencv-doc Aloe images not installed";
  const int shift = 11;
  const Image8 left = test::from_mat(aloe(cv::Rect(600, 500, 80, 40)));
  const Image8 right = test::from_mat(aloe(cv::Rect(600 + shift, 500, 80, 40)));
  const CensusImage cl = census_transform(left, CensusParams{7});
  const CensusImage cr = census_transform(right, CensusParams{7});
  const DisparityPair p = correlate(cl, cr, CorrelationParams{32});
  expect_same(p, reference_correlate(cl, cr, 32), "aloe");
  int hits = 0, total = 0;
  for (int y = 3; y < 37; ++y) {
    for (int x = shift + 3; x < 77; ++x, ++total) hits += p.left_to_right.at(x, y) == shift;
  }
  EXPECT_GT(hits, total * 9 / 10);
}

TEST(Correlation, StreamEqualsFrame) {
  const CensusImage l = random_codes(37, 23, 5, (std::uint64_t{1} << 48) - 1);
  const CensusImage r = random_codes(37, 23, 6, (std::uint64_t{1} << 48) - 1);
  const DisparityPair frame = correlate(l, r, CorrelationParams{64});
  CorrelationStream stream(CorrelationParams{64}, 37);
  for (int y = 0; y < 23; ++y) {
    const auto lines = stream.push(l.row(y), r.row(y));
    const std::uint8_t* lr = lines.left_to_right;
    const std::uint8_t* rl = lines.right_to_left;
    EXPECT_TRUE(std::equal(lr, lr + 37, frame.left_to_right.row(y))) << "row " << y;
    EXPECT_TRUE(std::equal(rl, rl + 37, frame.right_to_left.row(y))) << "row " << y;
  }
}

// The block's run-time MAX_DISPARITY: a stream over 0..d, d below the synthesised 64,
// against the naive reference over the same 0..d, on codes whose best match is often beyond d.
TEST(Correlation, StreamAtARuntimeRangeBelowTheSynthesisedOneMatchesTheReference) {
  const CensusImage l = random_codes(61, 9, 71, (std::uint64_t{1} << 48) - 1);
  const CensusImage r = random_codes(61, 9, 72, (std::uint64_t{1} << 48) - 1);
  for (int d : {0, 3, 20}) {
    const DisparityPair want = reference_correlate(l, r, d);
    CorrelationStream stream(CorrelationParams{d}, 61);
    for (int y = 0; y < 9; ++y) {
      const auto lines = stream.push(l.row(y), r.row(y));
      for (int x = 0; x < 61; ++x) {
        ASSERT_LE(lines.left_to_right[x], d) << "d=" << d;
        ASSERT_EQ(lines.left_to_right[x], want.left_to_right.at(x, y)) << "d=" << d << " x=" << x << " y=" << y;
        ASSERT_EQ(lines.right_to_left[x], want.right_to_left.at(x, y)) << "d=" << d << " x=" << x << " y=" << y;
      }
    }
  }
}

TEST(Correlation, RejectsBadParameters) {
  EXPECT_THROW(CorrelationParams{255}.validate(), std::invalid_argument);
  EXPECT_THROW(CorrelationParams{-1}.validate(), std::invalid_argument);
  EXPECT_THROW(correlate(CensusImage(4, 4), CensusImage(5, 4), CorrelationParams{2}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
