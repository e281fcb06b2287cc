#include "models/kernels/census.h"

#include <bitset>

#include <gtest/gtest.h>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::random_image;

// Reference written per pixel: collect the comparison results as characters
// in raster order, then let std::bitset parse them (first char = MSB).
CensusImage reference_census(const Image8& in, int n, bool zero_border = false) {
  const int r = n / 2;
  CensusImage out(in.width, in.height);
  auto px = [&](int x, int y) -> int {
    if (zero_border && (x < 0 || y < 0 || x >= in.width || y >= in.height)) return 0;
    x = std::min(std::max(x, 0), in.width - 1);
    y = std::min(std::max(y, 0), in.height - 1);
    return in.at(x, y);
  };
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      std::string bits;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx == 0 && dy == 0) continue;
          bits += px(x + dx, y + dy) < px(x, y) ? '1' : '0';
        }
      }
      out.at(x, y) = std::bitset<64>(bits).to_ullong();
    }
  }
  return out;
}

TEST(Census, HandMadeThreeByThree) {
  Image8 in(3, 3);
  const std::uint8_t v[9] = {1, 9, 1, 9, 5, 9, 1, 9, 1};
  std::copy(v, v + 9, in.pixels.begin());
  // Raster order skipping the centre: 1 9 1 9 | 9 1 9 1 -> 1010 0101.
  EXPECT_EQ(census_transform(in, CensusParams{3}).at(1, 1), 0xA5u);
  // Corner (0,0) = 1: nothing is smaller, replicated neighbours are equal.
  EXPECT_EQ(census_transform(in, CensusParams{3}).at(0, 0), 0u);
  // Equal neighbours give 0 bits (strict comparison).
  EXPECT_EQ(census_transform(Image8(5, 5, 7), CensusParams{5}), CensusImage(5, 5, 0));
}

TEST(Census, MatchesBitsetReference) {
  for (int n : {3, 5, 7}) {
    for (unsigned seed : {11u, 12u}) {
      const Image8 in = random_image(37, 23, seed, 0, n == 7 ? 255 : 8);  // small range: many ties
      const CensusImage got = census_transform(in, CensusParams{n});
      ASSERT_EQ(got, reference_census(in, n)) << "n=" << n << " seed=" << seed;
    }
  }
}

TEST(Census, UsesOnlyTheLowBitsAndMatchesOnAloe) {
  const Image8 in = test::aloe_crop(500, 400, 96, 64);
  if (in.empty()) GTEST_SKIP() << "opencv-doc Aloe images not installed";
  const CensusImage got = census_transform(in, CensusParams{7});
  EXPECT_EQ(got, reference_census(in, 7));
  std::uint64_t all = 0;
  for (auto c : got.pixels) all |= c;
  EXPECT_EQ(all >> 48, 0u);
  EXPECT_NE(all >> 47, 0u) << "the MSB (top-left neighbour) is never set on a real image?";
}

TEST(Census, ZeroBorderReadsZerosOutsideTheImage) {
  CensusParams p{5};
  p.border = CensusParams::Border::zero;
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 in = random_image(w, h, 31u + w, 1, 255);
    EXPECT_EQ(census_transform(in, p), reference_census(in, 5, true)) << w << "x" << h;
    CensusStream stream(p, w, p.vertical_border());
    EXPECT_EQ(test::run_stream<std::uint64_t>(stream, in), reference_census(in, 5, true)) << w << "x" << h;
  }
}

TEST(Census, StreamEqualsFrame) {
  for (int n : {3, 5, 7}) {
    for (auto [w, h] : test::stream_sizes()) {
      const Image8 in = random_image(w, h, 21u + w + h);
      CensusStream stream(CensusParams{n}, w);
      EXPECT_EQ(test::run_stream<std::uint64_t>(stream, in), census_transform(in, CensusParams{n}))
          << "n=" << n << " " << w << "x" << h;
    }
  }
}

TEST(Census, RejectsBadWindows) {
  EXPECT_THROW(census_transform(Image8(8, 8), CensusParams{6}), std::invalid_argument);
  EXPECT_THROW(census_transform(Image8(8, 8), CensusParams{9}), std::invalid_argument);
  EXPECT_THROW(CensusStream(CensusParams{1}, 8), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
