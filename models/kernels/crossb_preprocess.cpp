#include "models/kernels/crossb_preprocess.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

CrossbPreprocessParams CrossbPreprocessParams::with_radius(int r) {
  CrossbPreprocessParams p;
  p.tophat_radius = r;
  p.size = crossb::window_rows(r);
  return p;
}

void CrossbPreprocessParams::validate() const {
  if (tophat_radius < 1 || tophat_radius > 7)
    throw std::invalid_argument("cross-based pre-processing: tophat_radius " + std::to_string(tophat_radius) +
                                " must be in 1..7");
  if (size != crossb::window_rows(tophat_radius))
    throw std::invalid_argument("cross-based pre-processing: the window is " +
                                std::to_string(crossb::window_rows(tophat_radius)) + " rows for tophat_radius " +
                                std::to_string(tophat_radius) + ", not " + std::to_string(size));
}

void crossb_tophat_row(const std::uint8_t* const* rows, int width, int radius, std::uint8_t* eroded,
                       std::uint8_t* out) {
  // E at rows -r .. r of the centre (2 r + 1 rows), each the minimum of its own 2 r + 1 rows.
  for (int m = 0; m <= 2 * radius; ++m) {
    std::uint8_t* e = eroded + std::size_t(m) * width;
    std::copy(rows[m], rows[m] + width, e);
    for (int j = 1; j <= 2 * radius; ++j)
      for (int x = 0; x < width; ++x) e[x] = std::min(e[x], rows[m + j][x]);
  }
  std::copy(eroded, eroded + width, out);
  for (int m = 1; m <= 2 * radius; ++m)
    for (int x = 0; x < width; ++x) out[x] = std::max(out[x], eroded[std::size_t(m) * width + x]);
  const std::uint8_t* y = rows[2 * radius];
  for (int x = 0; x < width; ++x) out[x] = static_cast<std::uint8_t>(y[x] - out[x]);
}

CrossbPreprocessRowKernel::CrossbPreprocessRowKernel(const CrossbPreprocessParams& p, int width)
    : width_((p.validate(), detail::check_width("cross-based pre-processing", width), width)), r_(p.tophat_radius),
      eroded_(std::size_t(2 * p.tophat_radius + 1) * width), tophat_(std::size_t(5) * (width + 4)),
      centre_(std::size_t(5) * (width + 4)), row_(std::size_t(width)) {}

void CrossbPreprocessRowKernel::operator()(const std::uint8_t* const* rows, std::uint32_t* out) {
  // Window row 2 r + 2 is the centre; T at rows centre - 2 .. centre + 2 each
  // takes the 4 r + 1 rows around it.
  const int stride = width_ + 4;
  for (int t = 0; t < 5; ++t) {
    crossb_tophat_row(rows + t, width_, r_, eroded_.data(), row_.data());
    detail::pad_row(row_.data(), width_, 2, tophat_.data() + std::size_t(t) * stride);
    detail::pad_row(rows[2 * r_ + t], width_, 2, centre_.data() + std::size_t(t) * stride);
  }
  const std::uint8_t* yc = centre_.data() + 2 * stride + 2;
  const std::uint8_t* tc = tophat_.data() + 2 * stride + 2;
  for (int x = 0; x < width_; ++x) {
    int fy = 0, ft = 0;
    for (int i = 0; i < 6; ++i) {
      const int o = crossb::kCensusOffsets[i][1] * stride + crossb::kCensusOffsets[i][0];
      fy |= (yc[x + o] < yc[x]) << i;
      ft |= (tc[x + o] < tc[x]) << i;
    }
    out[x] = crossb::record(yc[x], fy, ft);
  }
}

namespace {

struct TophatRowKernel {
  int width, radius;
  std::vector<std::uint8_t> eroded;
  void operator()(const std::uint8_t* const* rows, std::uint8_t* out) {
    crossb_tophat_row(rows, width, radius, eroded.data(), out);
  }
};

}  // namespace

Image8 crossb_tophat(const Image8& in, int radius) {
  CrossbPreprocessParams::with_radius(radius).validate();
  detail::check_width("cross-based tophat", in.width);
  TophatRowKernel kernel{in.width, radius, std::vector<std::uint8_t>(std::size_t(2 * radius + 1) * in.width)};
  Image8 out;
  detail::run_window_frame(in, 4 * radius + 1, kernel, out);
  return out;
}

CrossRecordImage crossb_preprocess(const Image8& in, const CrossbPreprocessParams& p) {
  CrossbPreprocessRowKernel kernel(p, in.width);
  CrossRecordImage out;
  detail::run_window_frame(in, p.size, kernel, out);
  return out;
}

}  // namespace stereovp::kernels
