// The x-Sobel prefilter against OpenCV: cv::Sobel's 3x3 x-derivative with
// BORDER_REFLECT_101, clipped and offset as StereoBM's preFilterCap does, with
// StereoBM's edge rules (first/last column and the last row of an odd-height
// image are the cap). Frame form and line-streaming form agree on every size.
#include "models/kernels/xsobel_prefilter.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

using test::from_mat;
using test::random_image;

Image8 opencv_reference(const Image8& in, int cap, bool xf_rows = false) {
  cv::Mat d;
  cv::Sobel(test::to_mat(in), d, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REFLECT_101);
  Image8 out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const bool edge_row = xf_rows ? (y == 0 || y == in.height - 1) : (in.height % 2 == 1 && y == in.height - 1);
      const bool edge = x == 0 || x == in.width - 1 || edge_row;
      const int v = std::clamp<int>(d.at<short>(y, x), -cap, cap) + cap;
      out.at(x, y) = static_cast<std::uint8_t>(edge ? cap : v);
    }
  return out;
}

XSobelParams with_cap(int cap) {
  XSobelParams p;
  p.pre_filter_cap = cap;
  return p;
}

TEST(XSobelPrefilter, EqualsOpenCvOnFullSizeAloe) {
  for (const char* view : {"aloeL.jpg", "aloeR.jpg"}) {
    const cv::Mat m = test::load_aloe(view);
    ASSERT_FALSE(m.empty()) << "opencv-doc's Aloe is missing";
    const Image8 img = from_mat(m);
    ASSERT_EQ(img.height % 2, 0) << "1282x1110: the even case";
    for (int cap : {31, 63, 1}) EXPECT_EQ(xsobel_prefilter(img, with_cap(cap)), opencv_reference(img, cap)) << view << " cap " << cap;
  }
}

TEST(XSobelPrefilter, EqualsOpenCvOnOddHeightAloe) {
  cv::Mat small;
  cv::resize(test::load_aloe("aloeL.jpg"), small, cv::Size(385, 333), 0, 0, cv::INTER_AREA);
  const Image8 img = from_mat(small);
  EXPECT_EQ(xsobel_prefilter(img, with_cap(31)), opencv_reference(img, 31));
}

TEST(XSobelPrefilter, EqualsOpenCvOnRandomImagesOfAnySize) {
  unsigned seed = 1;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{37, 23}, {64, 32}, {1, 1}, {1, 6}, {6, 1}, {2, 2}, {3, 3}, {2, 7}}) {
    const Image8 img = random_image(w, h, seed++);
    for (int cap : {1, 15, 63}) EXPECT_EQ(xsobel_prefilter(img, with_cap(cap)), opencv_reference(img, cap)) << w << "x" << h;
  }
}

TEST(XSobelPrefilter, StreamEqualsFrame) {
  unsigned seed = 40;
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 img = random_image(w, h, seed++);
    XSobelStream stream(with_cap(20), w);
    for (int frame = 0; frame < 2; ++frame)
      EXPECT_EQ(test::run_stream<std::uint8_t>(stream, img), xsobel_prefilter(img, with_cap(20))) << w << "x" << h;
  }
}

// XfOpenCV's prefilter: the same derivative, the first and last rows cap.
TEST(XSobelPrefilter, XfRowsAreCapAtTheTopAndBottom) {
  unsigned seed = 60;
  for (auto [w, h] : test::stream_sizes()) {
    const Image8 img = random_image(w, h, seed++);
    XSobelParams p = with_cap(17);
    p.rows = XSobelParams::Rows::xf;
    EXPECT_EQ(xsobel_prefilter(img, p), opencv_reference(img, 17, true)) << w << "x" << h;
    XSobelStream stream(p, w);
    EXPECT_EQ(test::run_stream<std::uint8_t>(stream, img), opencv_reference(img, 17, true)) << w << "x" << h;
  }
}

TEST(XSobelPrefilter, RejectsCapsOpenCvRejects) {
  EXPECT_THROW(xsobel_prefilter(random_image(8, 8, 1), with_cap(0)), std::invalid_argument);
  EXPECT_THROW(xsobel_prefilter(random_image(8, 8, 1), with_cap(64)), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
