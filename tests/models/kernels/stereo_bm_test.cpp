// xf::StereoBM's kernel against a reference written from its equations (SAD
// summed pixel by pixel for every disparity, the prefilter from cv::Sobel),
// both instruction sets, frame and line-streaming forms, and against
// cv::StereoBM on Aloe, which computes the same numbers except where xf's
// prefilter differs (its first and last rows).
#include "models/kernels/stereo_bm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/calib3d.hpp>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::from_mat;

Image8 xf_prefilter(const Image8& in, int cap) {
  cv::Mat d;
  cv::Sobel(test::to_mat(in), d, CV_16S, 1, 0, 3);
  Image8 out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const bool edge = x == 0 || y == 0 || x == in.width - 1 || y == in.height - 1;
      out.at(x, y) = static_cast<std::uint8_t>(edge ? cap : std::clamp<int>(d.at<short>(y, x), -cap, cap) + cap);
    }
  return out;
}

Image16 reference_bm(const Image8& left, const Image8& right, const StereoBMParams& p) {
  const Image8 l = xf_prefilter(left, p.pre_filter_cap), r = xf_prefilter(right, p.pre_filter_cap);
  const int rad = p.window / 2, n = p.num_disparities, d0 = p.min_disparity;
  Image16 out(left.width, left.height, 0);
  std::vector<int> sad(static_cast<std::size_t>(n));
  for (int y = rad; y < left.height - rad; ++y) {
    for (int x = d0 + n - 1 + rad; x < left.width - rad; ++x) {
      int texture = 0;
      for (int i = -rad; i <= rad; ++i)
        for (int j = -rad; j <= rad; ++j) texture += std::abs(l.at(x + j, y + i) - p.pre_filter_cap);
      if (texture < p.texture_threshold) continue;
      int best = 0;
      for (int d = 0; d < n; ++d) {
        int s = 0;
        for (int i = -rad; i <= rad; ++i)
          for (int j = -rad; j <= rad; ++j) s += std::abs(l.at(x + j, y + i) - r.at(x + j - d0 - d, y + i));
        sad[d] = s;
        if (s <= sad[best]) best = d;  // the largest disparity on a tie
      }
      const int thresh = sad[best] + sad[best] * p.uniqueness_ratio / 100;
      bool unique = true;
      for (int d = 0; d < n && p.uniqueness_ratio > 0; ++d)
        if (std::abs(d - best) > 1 && sad[d] <= thresh) unique = false;
      if (!unique) continue;
      const int pv = best > 0 ? sad[best - 1] : sad[best + 1];
      const int nv = best < n - 1 ? sad[best + 1] : sad[best - 1];
      const int k = pv + nv - 2 * sad[best] + std::abs(pv - nv);
      const int delta = k ? (pv - nv) * 256 / k : 0;
      out.at(x, y) = static_cast<std::uint16_t>(((d0 + best) * 256 + delta + 15) >> 4);
    }
  }
  return out;
}

struct Pair {
  Image8 left, right;
};

Pair aloe_pair(int x, int y, int w, int h) {
  const cv::Mat l = test::load_aloe("aloeL.jpg"), r = test::load_aloe("aloeR.jpg");
  if (l.empty() || r.empty()) return {};
  cv::Mat ls, rs;
  cv::resize(l, ls, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  cv::resize(r, rs, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  return {from_mat(ls(cv::Rect(x, y, w, h))), from_mat(rs(cv::Rect(x, y, w, h)))};
}

std::vector<KernelIsa> isas() {
  std::vector<KernelIsa> v{KernelIsa::Generic};
  if (kernel_isa_supported(KernelIsa::Avx2)) v.push_back(KernelIsa::Avx2);
  return v;
}

TEST(StereoBM, EqualsTheReferenceOnAloeCrops) {
  const Pair pair = aloe_pair(60, 70, 71, 37);
  ASSERT_FALSE(pair.left.empty()) << "opencv-doc's Aloe is missing";
  struct Case {
    int window, n, min_d, uniqueness, texture, cap;
  };
  for (const Case c : {Case{5, 16, 0, 15, 10, 31}, Case{7, 32, 0, 0, 0, 63}, Case{9, 16, 4, 50, 200, 20},
                       Case{5, 2, 0, 15, 10, 31}, Case{11, 24, 2, 5, 10000, 1}}) {
    StereoBMParams p;
    p.window = c.window, p.num_disparities = c.n, p.min_disparity = c.min_d;
    p.uniqueness_ratio = c.uniqueness, p.texture_threshold = c.texture, p.pre_filter_cap = c.cap;
    const Image16 want = reference_bm(pair.left, pair.right, p);
    for (KernelIsa isa : isas())
      EXPECT_EQ(stereo_bm(pair.left, pair.right, p, isa), want) << "window " << c.window << " N " << c.n;
  }
}

TEST(StereoBM, EqualsTheReferenceOnNoiseWithTies) {
  // Few grey levels: many equal SADs, so the tie and uniqueness rules decide.
  const Image8 l = test::random_image(40, 19, 3, 0, 3), r = test::random_image(40, 19, 4, 0, 3);
  StereoBMParams p;
  p.window = 5, p.num_disparities = 8, p.texture_threshold = 0;
  for (int u : {0, 15, 60}) {
    p.uniqueness_ratio = u;
    for (KernelIsa isa : isas()) EXPECT_EQ(stereo_bm(l, r, p, isa), reference_bm(l, r, p)) << "uniqueness " << u;
  }
}

TEST(StereoBM, StreamEqualsFrameAcrossFramesAndTinySizes) {
  StereoBMParams p;
  p.window = 7, p.num_disparities = 16;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{41, 23}, {41, 6}, {41, 1}, {10, 12}, {1, 1}, {23, 7}}) {
    const Image8 l = test::random_image(w, h, 7u + w), r = test::random_image(w, h, 8u + h);
    StereoBMStream stream(p, w);
    for (int frame = 0; frame < 2; ++frame) {
      Image16 got(w, h);
      int y = 0;
      for (int row = 0; row < h; ++row)
        if (const std::uint16_t* line = stream.push(l.row(row), r.row(row))) std::copy(line, line + w, got.row(y++));
      while (const std::uint16_t* line = stream.flush()) {
        ASSERT_LT(y, h);
        std::copy(line, line + w, got.row(y++));
      }
      ASSERT_EQ(y, h) << w << "x" << h;
      EXPECT_EQ(got, stereo_bm(l, r, p)) << w << "x" << h << " frame " << frame;
      EXPECT_EQ(got, reference_bm(l, r, p)) << w << "x" << h;
    }
  }
}

// cv::StereoBM with the same settings (x-Sobel prefilter, speckle filter and
// left-right check off): equal wherever xf's prefilter equals OpenCV's, i.e.
// outside the output rows whose window reaches the first or last input row.
TEST(StereoBM, EqualsOpenCvOutsideThePrefilterEdgeRows) {
  const cv::Mat lm = test::load_aloe("aloeL.jpg"), rm = test::load_aloe("aloeR.jpg");
  ASSERT_FALSE(lm.empty());
  cv::Mat ls, rs;
  cv::resize(lm, ls, cv::Size(641, 554), 0, 0, cv::INTER_AREA);  // even height: both edge rows differ
  cv::resize(rm, rs, cv::Size(641, 554), 0, 0, cv::INTER_AREA);
  StereoBMParams p;
  p.window = 15, p.num_disparities = 64, p.uniqueness_ratio = 15, p.texture_threshold = 10;
  auto bm = cv::StereoBM::create(p.num_disparities, p.window);
  bm->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);
  bm->setPreFilterCap(p.pre_filter_cap);
  bm->setUniquenessRatio(p.uniqueness_ratio);
  bm->setTextureThreshold(p.texture_threshold);
  bm->setSpeckleWindowSize(0);
  bm->setDisp12MaxDiff(-1);
  cv::Mat cv_disp;
  bm->compute(ls, rs, cv_disp);
  const Image16 got = stereo_bm(from_mat(ls), from_mat(rs), p);
  const int r = p.window / 2;
  long compared = 0, equal = 0, valid = 0;
  for (int y = 0; y < got.height; ++y) {
    if (y == r || y == got.height - 1 - r) continue;
    for (int x = 0; x < got.width; ++x) {
      const int want = std::max<int>(cv_disp.at<short>(y, x), 0);  // OpenCV's invalid is -16
      ++compared;
      equal += got.at(x, y) == want;
      valid += got.at(x, y) != 0;
    }
  }
  EXPECT_EQ(equal, compared);
  EXPECT_GT(valid, compared / 3) << "a test that compares mostly invalid pixels proves little";
}

TEST(StereoBM, RejectsWhatXfRejects) {
  const Image8 img = test::random_image(32, 32, 1);
  auto with = [](auto set) {
    StereoBMParams p;
    set(p);
    return p;
  };
  EXPECT_THROW(stereo_bm(img, img, with([](auto& p) { p.window = 4; })), std::invalid_argument);
  EXPECT_THROW(stereo_bm(img, img, with([](auto& p) { p.window = 23; })), std::invalid_argument);
  EXPECT_THROW(stereo_bm(img, img, with([](auto& p) { p.num_disparities = 1; })), std::invalid_argument);
  EXPECT_THROW(stereo_bm(img, img, with([](auto& p) { p.pre_filter_cap = 64; })), std::invalid_argument);
  EXPECT_THROW(stereo_bm(img, test::random_image(31, 32, 1), StereoBMParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
