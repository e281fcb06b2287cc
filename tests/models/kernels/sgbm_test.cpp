// xf::SemiGlobalBM's kernel against a reference written from its equations:
// a 5x5 census with zero border computed pixel by pixel, the whole cost
// volume, each path's recursion over the whole image, then the argmin. Both
// instruction sets, every direction count, frame and line-streaming forms.
#include "models/kernels/sgbm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::from_mat;

std::uint32_t census5(const Image8& img, int x, int y) {
  auto px = [&](int xx, int yy) {
    return xx < 0 || yy < 0 || xx >= img.width || yy >= img.height ? 0 : img.at(xx, yy);
  };
  std::uint32_t code = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (dx || dy) code = (code << 1) | (px(x + dx, y + dy) < img.at(x, y) ? 1u : 0u);
  return code;
}

Image8 reference_sgbm(const Image8& left, const Image8& right, const SgbmParams& p) {
  const int w = left.width, h = left.height, n = p.num_disparities;
  auto at = [&](int x, int y, int d) { return (static_cast<std::size_t>(y) * w + x) * n + d; };
  std::vector<int> cost(static_cast<std::size_t>(w) * h * n);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int d = 0; d < n; ++d) {
        const std::uint32_t r = x - d >= 0 ? census5(right, x - d, y) : 0;
        cost[at(x, y, d)] = __builtin_popcount(census5(left, x, y) ^ r);
      }
  // Paths in xf's order: from the left, upper left, above, upper right.
  const int steps[4][2] = {{-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  std::vector<int> total(cost.size(), 0), path(cost.size());
  for (int r = 0; r < p.directions; ++r) {
    const int sx = steps[r][0], sy = steps[r][1];
    for (int y = 0; y < h; ++y)
      for (int x0 = 0; x0 < w; ++x0) {
        const int x = sx > 0 ? w - 1 - x0 : x0;  // visit every predecessor first
        const int qx = x + sx, qy = y + sy;
        for (int d = 0; d < n; ++d) {
          int v = cost[at(x, y, d)];
          if (qx >= 0 && qy >= 0 && qx < w) {
            int prev_min = path[at(qx, qy, 0)];
            for (int k = 1; k < n; ++k) prev_min = std::min(prev_min, path[at(qx, qy, k)]);
            int best = std::min(path[at(qx, qy, d)], prev_min + p.p2);
            if (d > 0) best = std::min(best, path[at(qx, qy, d - 1)] + p.p1);
            if (d < n - 1) best = std::min(best, path[at(qx, qy, d + 1)] + p.p1);
            v += best - prev_min;
          }
          path[at(x, y, d)] = v;
        }
      }
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += path[i];
  }
  Image8 out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int best = 0;
      for (int d = 1; d < n; ++d)
        if (total[at(x, y, d)] < total[at(x, y, best)]) best = d;
      out.at(x, y) = static_cast<std::uint8_t>(best);
    }
  return out;
}

std::vector<KernelIsa> isas() {
  std::vector<KernelIsa> v{KernelIsa::Generic};
  if (kernel_isa_supported(KernelIsa::Avx2)) v.push_back(KernelIsa::Avx2);
  return v;
}

TEST(Sgbm, EqualsTheReferenceOnAnAloeCropForEveryDirectionCount) {
  const cv::Mat l = test::load_aloe("aloeL.jpg"), r = test::load_aloe("aloeR.jpg");
  ASSERT_FALSE(l.empty()) << "opencv-doc's Aloe is missing";
  cv::Mat ls, rs;
  cv::resize(l, ls, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  cv::resize(r, rs, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
  const Image8 left = from_mat(ls(cv::Rect(80, 90, 57, 29))), right = from_mat(rs(cv::Rect(80, 90, 57, 29)));
  for (int dirs : {2, 3, 4}) {
    SgbmParams p;
    p.num_disparities = 32, p.directions = dirs, p.p1 = 20, p.p2 = 40;
    const Image8 want = reference_sgbm(left, right, p);
    for (KernelIsa isa : isas()) EXPECT_EQ(sgbm(left, right, p, isa), want) << dirs << " directions";
  }
}

TEST(Sgbm, EqualsTheReferenceAtThePenaltyLimitsAndTinyRanges) {
  const Image8 l = test::random_image(23, 11, 5), r = test::random_image(23, 11, 6);
  for (auto [n, p1, p2] : std::vector<std::tuple<int, int, int>>{{2, 0, 1}, {5, 99, 100}, {16, 7, 100}}) {
    SgbmParams p;
    p.num_disparities = n, p.p1 = p1, p.p2 = p2;
    for (KernelIsa isa : isas()) EXPECT_EQ(sgbm(l, r, p, isa), reference_sgbm(l, r, p)) << n << " " << p1 << " " << p2;
  }
}

TEST(Sgbm, StreamEqualsFrameAcrossFramesAndTinySizes) {
  SgbmParams p;
  p.num_disparities = 8, p.directions = 4;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{19, 13}, {1, 1}, {2, 5}, {7, 2}, {3, 3}}) {
    const Image8 l = test::random_image(w, h, 9u + w), r = test::random_image(w, h, 10u + h);
    SgbmStream stream(p, w);
    for (int frame = 0; frame < 2; ++frame) {
      Image8 got(w, h);
      int y = 0;
      for (int row = 0; row < h; ++row)
        if (const std::uint8_t* line = stream.push(l.row(row), r.row(row))) std::copy(line, line + w, got.row(y++));
      while (const std::uint8_t* line = stream.flush()) {
        ASSERT_LT(y, h);
        std::copy(line, line + w, got.row(y++));
      }
      ASSERT_EQ(y, h);
      EXPECT_EQ(got, reference_sgbm(l, r, p)) << w << "x" << h << " frame " << frame;
    }
  }
}

TEST(Sgbm, RejectsWhatXfRejects) {
  const Image8 img = test::random_image(16, 16, 1);
  auto run = [&](int n, int dirs, int p1, int p2) {
    SgbmParams p;
    p.num_disparities = n, p.directions = dirs, p.p1 = p1, p.p2 = p2;
    return sgbm(img, img, p);
  };
  EXPECT_THROW(run(257, 4, 20, 40), std::invalid_argument);
  EXPECT_THROW(run(64, 5, 20, 40), std::invalid_argument);
  EXPECT_THROW(run(64, 4, 40, 40), std::invalid_argument);
  EXPECT_THROW(run(64, 4, 20, 101), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
