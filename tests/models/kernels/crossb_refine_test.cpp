// Cross-based refinement against a naive reference written from its three
// steps: the left-right check, seed 003's equation (3) as a histogram of the
// reliable disparities in the vertical-first region (pixel by pixel arms,
// clamped coordinates), and the background inpainting (nearest voted pixels
// left and right, the smaller); on random maps and on the matcher's maps of
// an Aloe crop; the streaming form equals the frame form.
#include "models/kernels/crossb_refine.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "tests/models/kernels/crossb_test_util.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

Image8 naive(const CrossDisparityImage& left, const CrossDisparityImage& right, const CrossbRefineParams& p) {
  const int w = left.width, h = left.height;
  const auto reliable = [&](int x, int y) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    const int d = left.at(x, y) & 0xFF;
    return d <= p.max_disparity && x - d >= 0 && std::abs(d - (right.at(x - d, y) & 0xFF)) < p.delta;
  };
  const test::Luma luma{[&](int x, int y) { return left.at(x, y) >> 8; }, w, h};
  Image8 out(w, h);
  for (int y = 0; y < h; ++y) {
    std::vector<int> voted(std::size_t(w), -1);
    for (int x = 0; x < w; ++x) {
      std::map<int, long> alpha;
      test::naive_region_sum(luma, x, y, p.max_arm, p.tau, [&](int qx, int qy) {
        if (reliable(qx, qy)) ++alpha[left.at(std::clamp(qx, 0, w - 1), std::clamp(qy, 0, h - 1)) & 0xFF];
        return 0L;
      });
      long most = 0;
      for (auto [d, n] : alpha)  // ascending d: the smallest wins a tie
        if (n > most) {
          most = n;
          voted[std::size_t(x)] = d;
        }
    }
    for (int x = 0; x < w; ++x) {
      int l = -1, r = -1;
      for (int i = x; i >= 0 && l < 0; --i) l = voted[std::size_t(i)];
      for (int i = x; i < w && r < 0; ++i) r = voted[std::size_t(i)];
      const int v = l < 0 ? r : (r < 0 ? l : std::min(l, r));
      out.at(x, y) = static_cast<std::uint8_t>(std::max(v, 0));
    }
  }
  return out;
}

CrossDisparityImage random_map(int w, int h, unsigned seed, int max_d) {
  std::mt19937 rng(seed);
  CrossDisparityImage img(w, h);
  for (auto& v : img.pixels) v = static_cast<std::uint16_t>(int(rng() % (max_d + 1)) | int(rng() % 3) * 40 << 8);
  return img;
}

CrossbRefineParams params(int arm, int d, int tau, int delta) {
  CrossbRefineParams p = CrossbRefineParams::with_arm(arm);
  p.max_disparity = d;
  p.tau = tau;
  p.delta = delta;
  return p;
}

TEST(CrossbRefine, EqualsNaiveReferenceOnRandomMaps) {
  unsigned seed = 21;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{25, 13}, {1, 1}, {6, 2}, {17, 1}}) {
    // Disparities 0..4 on a few luminance levels: many reliable pixels, real votes.
    const CrossDisparityImage l = random_map(w, h, seed++, 4), r = random_map(w, h, seed++, 4);
    for (const auto& p : {params(3, 4, 20, 2), params(1, 8, 1, 1), params(4, 4, 40, 5), params(2, 3, 255, 3)}) {
      EXPECT_EQ(crossb_refine(l, r, p), naive(l, r, p))
          << w << "x" << h << " arm " << p.max_arm << " delta " << p.delta;
    }
  }
}

TEST(CrossbRefine, EqualsNaiveReferenceOnAloeMaps) {
  const Image8 l = test::aloe_crop(250, 200, 60, 24);
  ASSERT_FALSE(l.pixels.empty()) << "opencv-doc's Aloe is missing";
  const cv::Mat rm = test::load_aloe("aloeR.jpg");
  const Image8 r = test::from_mat(rm(cv::Rect(250, 200, 60, 24)));
  CrossbMatchingParams mp = CrossbMatchingParams::with_arm(5);
  mp.max_disparity = 20;
  const CrossDisparities maps = crossb_match(crossb_preprocess(l, {}), crossb_preprocess(r, {}), mp);
  const CrossbRefineParams p = params(5, 20, 20, 2);
  EXPECT_EQ(crossb_refine(maps.left, maps.right, p), naive(maps.left, maps.right, p));
}

TEST(CrossbRefine, NoReliablePixelFallsBackToTheRowsVotes) {
  // Only column 3 is consistent; with arm 1 the pixels further than 1 from
  // it have no reliable pixel in their region and take the nearest votes.
  CrossDisparityImage l(9, 3), r(9, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 9; ++x) {
      l.at(x, y) = static_cast<std::uint16_t>(1);
      r.at(x, y) = static_cast<std::uint16_t>(x == 2 ? 1 : 7);
    }
  const Image8 out = crossb_refine(l, r, params(1, 8, 1, 1));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 9; ++x) EXPECT_EQ(out.at(x, y), 1) << x << "," << y;
}

TEST(CrossbRefine, StreamEqualsFrame) {
  unsigned seed = 60;
  const CrossbRefineParams p = params(3, 5, 30, 2);
  for (auto [w, h] : test::stream_sizes()) {
    const CrossDisparityImage l = random_map(w, h, seed++, 5), r = random_map(w, h, seed++, 5);
    const Image8 frame = crossb_refine(l, r, p);
    CrossbRefineStream stream(p, w);
    for (int pass = 0; pass < 2; ++pass) {
      Image8 got(w, h);
      int y = 0;
      for (int row = 0; row < h; ++row)
        if (const std::uint8_t* line = stream.push(l.row(row), r.row(row))) std::copy(line, line + w, got.row(y++));
      while (const std::uint8_t* line = stream.flush()) std::copy(line, line + w, got.row(y++));
      ASSERT_EQ(y, h);
      EXPECT_EQ(got, frame) << w << "x" << h;
    }
  }
}

TEST(CrossbRefine, RejectsParametersOutOfRange) {
  const CrossDisparityImage m = random_map(8, 8, 1, 4);
  EXPECT_THROW(crossb_refine(m, m, params(0, 4, 20, 2)), std::invalid_argument);
  EXPECT_THROW(crossb_refine(m, m, params(3, 0, 20, 2)), std::invalid_argument);
  EXPECT_THROW(crossb_refine(m, m, params(3, 4, 0, 2)), std::invalid_argument);
  EXPECT_THROW(crossb_refine(m, m, params(3, 4, 20, 0)), std::invalid_argument);
  EXPECT_THROW(crossb_refine(m, random_map(8, 7, 1, 4), params(3, 4, 20, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
