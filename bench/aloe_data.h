// Loads the Middlebury 2006 Aloe pair shipped by Debian's opencv-doc.
//
// aloeGT.png is the left view's disparity at the full 1282x1110 resolution,
// in pixels, 0 = unknown (checked: StereoSGBM on the half-size pair gives
// est/GT = 0.50), max 211. A resize by sx scales disparities by sx, so with
// D = 64 every disparity fits when sx <= 64/211 = 0.303; 640x480 (sx = 0.499)
// leaves 4.0% of the known pixels above D = 64.
#pragma once

#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/kernels/image.h"

namespace stereovp::bench {

inline const char* kAloeDir = "/usr/share/doc/opencv-doc/examples/data/";

struct AloePair {
  cv::Mat left, right;  ///< 8-bit grey, resized
  cv::Mat gt;           ///< raw GT resized by nearest neighbour (raw values unchanged)
  double gt_scale = 1;  ///< pixels per raw GT unit at this size = width / 1282
};

inline cv::Mat read_grey(const std::string& name, int flags = cv::IMREAD_GRAYSCALE) {
  cv::Mat m = cv::imread(std::string(kAloeDir) + name, flags);
  if (m.empty()) {
    throw std::runtime_error(std::string("cannot read ") + kAloeDir + name +
                             " (install opencv-doc)");
  }
  return m;
}

/// The pair resized to width x height (INTER_AREA, as a camera binning would).
inline AloePair load_aloe(int width, int height) {
  AloePair p;
  const cv::Mat l = read_grey("aloeL.jpg"), r = read_grey("aloeR.jpg");
  const cv::Mat g = read_grey("aloeGT.png", cv::IMREAD_UNCHANGED);
  cv::resize(l, p.left, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::resize(r, p.right, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::resize(g, p.gt, cv::Size(width, height), 0, 0, cv::INTER_NEAREST);
  p.gt_scale = static_cast<double>(width) / g.cols;
  return p;
}

inline kernels::Image8 to_image(const cv::Mat& m) {
  kernels::Image8 img(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const auto* src = m.ptr<std::uint8_t>(y);
    std::copy(src, src + m.cols, img.row(y));
  }
  return img;
}

inline cv::Mat to_mat(const kernels::Image8& img) {
  cv::Mat m(img.height, img.width, CV_8U);
  for (int y = 0; y < img.height; ++y) {
    std::copy(img.row(y), img.row(y) + img.width, m.ptr<std::uint8_t>(y));
  }
  return m;
}

}  // namespace stereovp::bench
