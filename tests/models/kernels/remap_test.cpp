// xf::remap's kernel: against a reference written from its equations (with a
// window that holds every row), against cv::remap on real rectification maps
// (nearest: equal wherever both rounding rules pick the same source pixel;
// bilinear: within one grey level given the same 1/32-pixel grid), and the
// window: rows beyond win_rows/2 are misses.
#include "models/kernels/remap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::from_mat;
using Interp = RemapParams::Interpolation;

struct Maps {
  MapImage x, y;
  int max_shift = 0;  // largest |mapy - y| in rows, rounded up
};

// Rectification maps of a 640x480 camera with distortion and a small rotation.
Maps rectification_maps(int w, int h) {
  const cv::Matx33d k(560, 0, 322, 0, 565, 236, 0, 0, 1), knew(540, 0, 318, 0, 540, 240, 0, 0, 1);
  const cv::Vec<double, 5> dist(-0.28, 0.11, 0.0012, -0.0008, -0.02);
  cv::Matx33d r;
  cv::Rodrigues(cv::Vec3d(0.012, -0.025, 0.006), r);
  cv::Mat mx, my;
  cv::initUndistortRectifyMap(k, dist, r, knew, cv::Size(w, h), CV_32FC1, mx, my);
  Maps m{MapImage(w, h), MapImage(w, h)};
  double shift = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      m.x.at(x, y) = mx.at<float>(y, x);
      m.y.at(x, y) = my.at<float>(y, x);
      shift = std::max(shift, double(std::abs(my.at<float>(y, x) - y)));
    }
  m.max_shift = static_cast<int>(std::ceil(shift));
  return m;
}

Image8 reference_remap(const Image8& src, const Maps& m, Interp mode) {
  Image8 out(src.width, src.height, 0);
  auto px = [&](int x, int y) { return x >= src.width || y >= src.height ? 0 : src.at(x, y); };
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const float mx = m.x.at(x, y), my = m.y.at(x, y);
      if (!(mx <= src.width - 1 && my <= src.height - 1)) continue;
      if (mode == Interp::nearest) {
        const int xs = static_cast<int>(mx + 0.5f), ys = static_cast<int>(my + 0.5f);
        if (xs >= 0 && ys >= 0) out.at(x, y) = src.at(xs, ys);
      } else {
        const int X = static_cast<int>(mx * 32), Y = static_cast<int>(my * 32);
        if (X < 0 || Y < 0) continue;
        const int x0 = X / 32, y0 = Y / 32, fx = X % 32, fy = Y % 32;
        out.at(x, y) = static_cast<std::uint8_t>(
            (px(x0, y0) * (32 - fx) * (32 - fy) + px(x0 + 1, y0) * fx * (32 - fy) + px(x0, y0 + 1) * (32 - fx) * fy +
             px(x0 + 1, y0 + 1) * fx * fy) / 1024);
      }
    }
  return out;
}

Image8 aloe_640() {
  const cv::Mat m = test::load_aloe("aloeL.jpg");
  cv::Mat small;
  cv::resize(m, small, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  return from_mat(small);
}

RemapParams params(Interp mode, int win_rows) {
  RemapParams p;
  p.interpolation = mode;
  p.win_rows = win_rows;
  return p;
}

TEST(Remap, EqualsTheReferenceWhenTheWindowHoldsTheDisplacement) {
  const Image8 src = aloe_640();
  ASSERT_FALSE(src.empty()) << "opencv-doc's Aloe is missing";
  const Maps m = rectification_maps(src.width, src.height);
  ASSERT_GT(m.max_shift, 3) << "maps that move no row do not test the window";
  const int win = 2 * m.max_shift + 4;  // the loading row lies beyond every bilinear tap
  for (Interp mode : {Interp::nearest, Interp::bilinear}) {
    RemapStats stats;
    EXPECT_EQ(remap(src, m.x, m.y, params(mode, win), &stats), reference_remap(src, m, mode));
    EXPECT_EQ(stats.window_misses, 0u);
  }
}

// cv::remap (BORDER_CONSTANT 0) rounds the map half to even and keeps a
// coordinate that rounds into the image; xf truncates m + 0.5 and keeps one
// up to W-1. Wherever both pick the same source pixel the outputs are equal.
TEST(Remap, NearestEqualsOpenCvWhereverBothRulesPickTheSamePixel) {
  const Image8 src = aloe_640();
  const Maps m = rectification_maps(src.width, src.height);
  const Image8 got = remap(src, m.x, m.y, params(Interp::nearest, 2 * m.max_shift + 4));
  cv::Mat want;
  cv::remap(test::to_mat(src), want, test::to_mat(m.x), test::to_mat(m.y), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  long same_rule = 0, equal = 0;
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const float mx = m.x.at(x, y), my = m.y.at(x, y);
      const int cx = cvRound(mx), cy = cvRound(my);
      const bool cv_in = cx >= 0 && cy >= 0 && cx < src.width && cy < src.height;
      const int xx = static_cast<int>(mx + 0.5f), xy = static_cast<int>(my + 0.5f);
      const bool xf_in = xx >= 0 && xy >= 0 && mx <= src.width - 1 && my <= src.height - 1;
      if (cv_in != xf_in || (cv_in && (cx != xx || cy != xy))) continue;
      ++same_rule;
      equal += got.at(x, y) == want.at<std::uint8_t>(y, x);
    }
  EXPECT_EQ(equal, same_rule);
  EXPECT_GT(same_rule, long(src.width) * src.height * 99 / 100) << "the rules differ on more than 1% of the pixels";
}

// xf truncates the map to the 1/32-pixel grid and floors the weighted sum;
// OpenCV rounds both. Given maps already on the grid, OpenCV computes the
// same taps and weights, so the two differ by their final rounding only: at
// most one grey level wherever all four taps lie in the image.
TEST(Remap, BilinearIsWithinOneGreyLevelOfOpenCvOnTheSameGrid) {
  const Image8 src = aloe_640();
  Maps m = rectification_maps(src.width, src.height);
  for (auto* map : {&m.x, &m.y})
    for (float& v : map->pixels) v = std::floor(v * 32.0f) / 32.0f;
  const Image8 got = remap(src, m.x, m.y, params(Interp::bilinear, 2 * m.max_shift + 4));
  cv::Mat want;
  cv::remap(test::to_mat(src), want, test::to_mat(m.x), test::to_mat(m.y), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  long inside = 0, within = 0;
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const float mx = m.x.at(x, y), my = m.y.at(x, y);
      if (!(mx >= 0 && my >= 0 && mx <= src.width - 2 && my <= src.height - 2)) continue;
      ++inside;
      const int diff = got.at(x, y) - want.at<std::uint8_t>(y, x);
      within += diff <= 0 && diff >= -1;  // floor against round
    }
  EXPECT_EQ(within, inside);
  EXPECT_GT(inside, long(src.width) * src.height * 9 / 10);
}

TEST(Remap, RowsBeyondHalfTheWindowAreMisses) {
  const Image8 src = test::random_image(32, 24, 3, 1, 255);
  Maps m{MapImage(32, 24), MapImage(32, 24)};
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      m.x.at(x, y) = float(x);
      m.y.at(x, y) = float(std::min(23, y + 5));  // five rows down
    }
  for (Interp mode : {Interp::nearest, Interp::bilinear}) {
    RemapStats small, big;
    const Image8 cut = remap(src, m.x, m.y, params(mode, 8), &small);   // holds rows y-3 .. y+4
    const Image8 full = remap(src, m.x, m.y, params(mode, 12), &big);  // holds rows y-5 .. y+6
    EXPECT_EQ(big.window_misses, 0u);
    EXPECT_EQ(full, reference_remap(src, m, mode));
    EXPECT_GT(small.window_misses, 0u);
    EXPECT_EQ(cut.at(10, 0), 0) << "a miss reads 0";
  }
}

// Of the row streaming in, only the columns up to the output column are in.
TEST(Remap, TheLoadingRowIsInUpToTheOutputColumn) {
  const Image8 src = test::random_image(16, 8, 4, 1, 255);
  Maps m{MapImage(16, 8), MapImage(16, 8)};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      m.x.at(x, y) = x < 8 ? float(x) : float(x + 1);   // left half: the same column; right half: one ahead
      m.y.at(x, y) = float(std::min(7, y + 2));         // the row streaming in with win_rows 4
    }
  RemapStats stats;
  const Image8 got = remap(src, m.x, m.y, params(Interp::nearest, 4), &stats);
  EXPECT_EQ(got.at(3, 0), src.at(3, 2));
  EXPECT_EQ(got.at(9, 0), 0) << "column 10 of row 2 is not in yet at output column 9";
  EXPECT_GT(stats.window_misses, 0u);
}

TEST(Remap, RejectsBadWindows) {
  EXPECT_THROW(RemapStream(params(Interp::bilinear, 7), 8, 8), std::invalid_argument);
  EXPECT_THROW(RemapStream(params(Interp::nearest, 0), 8, 8), std::invalid_argument);
  EXPECT_NO_THROW(RemapStream(params(Interp::nearest, 7), 8, 8));
}

}  // namespace
}  // namespace stereovp::kernels
