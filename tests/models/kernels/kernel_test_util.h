// Shared helpers of the kernel tests: deterministic inputs, OpenCV bridges and
// a driver that runs any line stream over a whole image.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/kernels/image.h"

namespace stereovp::kernels::test {

inline const char* kAloeDir = "/usr/share/doc/opencv-doc/examples/data/";

/// Uniform random 8-bit image, values in [lo, hi], fixed seed.
inline Image8 random_image(int w, int h, unsigned seed, int lo = 0, int hi = 255) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(lo, hi);
  Image8 img(w, h);
  for (auto& p : img.pixels) p = static_cast<std::uint8_t>(dist(rng));
  return img;
}

inline Image8 from_mat(const cv::Mat& m) {
  Image8 img(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) img.at(x, y) = m.at<std::uint8_t>(y, x);
  }
  return img;
}

inline cv::Mat to_mat(const Image8& img) {
  cv::Mat m(img.height, img.width, CV_8U);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) m.at<std::uint8_t>(y, x) = img.at(x, y);
  }
  return m;
}

inline cv::Mat to_mat(const Image<float>& img) {
  cv::Mat m(img.height, img.width, CV_32F);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) m.at<float>(y, x) = img.at(x, y);
  }
  return m;
}

/// Grey Aloe view ("aloeL.jpg"/"aloeR.jpg"), empty when opencv-doc is missing.
inline cv::Mat load_aloe(const std::string& name) {
  return cv::imread(std::string(kAloeDir) + name, cv::IMREAD_GRAYSCALE);
}

/// A crop of the left Aloe view (textured middle of the image).
inline Image8 aloe_crop(int x, int y, int w, int h) {
  const cv::Mat m = load_aloe("aloeL.jpg");
  if (m.empty()) return {};
  return from_mat(m(cv::Rect(x, y, w, h)));
}

/// Feeds every row of `in` to a window stream, then flushes; collects lines.
template <typename TOut, typename Stream, typename TIn>
Image<TOut> run_stream(Stream& stream, const Image<TIn>& in) {
  Image<TOut> out(in.width, in.height);
  int y = 0;
  auto take = [&](const TOut* line) {
    ASSERT_LT(y, in.height) << "stream emitted more lines than it was fed";
    std::copy(line, line + in.width, out.row(y++));
  };
  for (int row = 0; row < in.height; ++row) {
    if (const TOut* line = stream.push(in.row(row))) take(line);
  }
  while (const TOut* line = stream.flush()) take(line);
  EXPECT_EQ(y, in.height) << "stream emitted too few lines";
  return out;
}

/// Sizes every frame == stream check runs over: odd, tiny, single row/column.
inline std::vector<std::pair<int, int>> stream_sizes() {
  return {{37, 23}, {1, 1}, {5, 1}, {1, 7}, {2, 2}, {16, 9}};
}

}  // namespace stereovp::kernels::test
