// ADSW pre-processing against a naive per-pixel reference written from the
// record definition (clamped coordinates, the mean absolute deviation as a
// real number against the thresholds), on random images and Aloe crops; the
// line-streaming form equals the frame form.
#include "models/kernels/adsw_preprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::random_image;

int pixel(const Image8& img, int x, int y) {
  return img.at(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1));
}

RecordImage naive(const Image8& img, double mad_low, double mad_high) {
  static const int census_at[6][2] = {{-2, -2}, {2, -2}, {-3, 0}, {3, 0}, {-2, 2}, {2, 2}};
  RecordImage out(img.width, img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int c = pixel(img, x, y);
      int census = 0;
      for (int i = 0; i < 6; ++i)
        if (pixel(img, x + census_at[i][0], y + census_at[i][1]) < c) census |= 1 << i;
      // The smoothed centre column quantised to 16 levels of 64 (sum of weights 4 x 16).
      const int seg = static_cast<int>(std::floor((pixel(img, x, y - 1) + 2.0 * c + pixel(img, x, y + 1)) / 64.0));
      double dev = 0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) dev += std::abs(pixel(img, x + dx, y + dy) - c);
      const double mad = dev / 48.0;  // the centre's own zero term is not a neighbour
      const int code = mad < mad_low ? 0 : (mad < mad_high ? 1 : 2);
      out.at(x, y) = static_cast<std::uint16_t>(seg | census << 4 | code << 10);
    }
  return out;
}

AdswPreprocessParams thresholds(int low, int high) {
  AdswPreprocessParams p;
  p.mad_low = low;
  p.mad_high = high;
  return p;
}

TEST(AdswPreprocess, EqualsNaiveReferenceOnRandomImages) {
  unsigned seed = 3;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{37, 23}, {1, 1}, {7, 2}, {2, 9}, {64, 16}}) {
    // A narrow value range makes every window code occur.
    const Image8 img = random_image(w, h, seed++, 100, 130);
    for (auto [lo, hi] : std::vector<std::pair<int, int>>{{4, 12}, {0, 0}, {8, 8}, {255, 255}})
      EXPECT_EQ(adsw_preprocess(img, thresholds(lo, hi)), naive(img, lo, hi)) << w << "x" << h << " " << lo << "/" << hi;
  }
}

TEST(AdswPreprocess, EqualsNaiveReferenceOnAloeWithEveryWindowCode) {
  const Image8 crop = test::aloe_crop(400, 300, 160, 120);
  ASSERT_FALSE(crop.empty()) << "opencv-doc's Aloe is missing";
  const RecordImage out = adsw_preprocess(crop, thresholds(4, 12));
  EXPECT_EQ(out, naive(crop, 4, 12));
  int codes[3] = {0, 0, 0};
  for (auto r : out.pixels) ++codes[adsw::window_code(r)];
  for (int c = 0; c < 3; ++c) EXPECT_GT(codes[c], 100) << "Aloe has flat, medium and textured areas: code " << c;
}

TEST(AdswPreprocess, FieldsOfAHandMadeWindow) {
  // A single dark pixel at (2,1) of an otherwise flat 100 image: for the
  // centre (4,3), whose 7x7 block lies inside the image, it is census offset
  // (-2,-2), bit 0; the deviation sum is 100, a mean absolute deviation of
  // 100/48 = 2.08: medium between 2 and 3.
  Image8 img(9, 7, 100);
  img.at(2, 1) = 0;
  const RecordImage out = adsw_preprocess(img, thresholds(2, 3));
  EXPECT_EQ(adsw::census(out.at(4, 3)), 1);
  EXPECT_EQ(adsw::window_code(out.at(4, 3)), 1);
  EXPECT_EQ(adsw::segment(out.at(4, 3)), 400 / 64);
  EXPECT_EQ(adsw::segment(out.at(2, 2)), 300 / 64) << "the dark pixel is the row above";
}

TEST(AdswPreprocess, StreamEqualsFrame) {
  unsigned seed = 60;
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 img = random_image(w, h, seed++);
    AdswPreprocessStream stream(thresholds(20, 60), w);
    for (int frame = 0; frame < 2; ++frame)
      EXPECT_EQ(test::run_stream<std::uint16_t>(stream, img), adsw_preprocess(img, thresholds(20, 60))) << w << "x" << h;
  }
}

TEST(AdswPreprocess, RejectsThresholdsOutOfOrder) {
  EXPECT_THROW(adsw_preprocess(random_image(8, 8, 1), thresholds(10, 9)), std::invalid_argument);
  EXPECT_THROW(adsw_preprocess(random_image(8, 8, 1), thresholds(-1, 9)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
