#include "models/kernels/median_filter.h"

#include <algorithm>
#include <array>

namespace stereovp::kernels {

namespace {
inline std::uint8_t min8(std::uint8_t a, std::uint8_t b) { return a < b ? a : b; }
inline std::uint8_t max8(std::uint8_t a, std::uint8_t b) { return a < b ? b : a; }
inline std::uint8_t med3(std::uint8_t a, std::uint8_t b, std::uint8_t c) {
  return max8(min8(a, b), min8(max8(a, b), c));
}
}  // namespace

MedianRowKernel::MedianRowKernel(const MedianParams& p, int width)
    : k_((p.validate(), detail::check_width("median filter", width), p.size)), width_(width),
      padded_(static_cast<std::size_t>(p.size) * (width + p.size - 1)) {
  if (k_ == 3) {
    lo_.resize(width + 2);
    mid_.resize(width + 2);
    hi_.resize(width + 2);
  }
}

void MedianRowKernel::operator()(const std::uint8_t* const* rows, std::uint8_t* out) {
  if (k_ == 1) {
    std::copy(rows[0], rows[0] + width_, out);
  } else if (k_ == 3) {
    run3(rows, out);
  } else {
    run_generic(rows, out);
  }
}

void MedianRowKernel::run3(const std::uint8_t* const* rows, std::uint8_t* out) {
  const int w = width_;
  const int pw = w + 2;
  std::uint8_t* p = padded_.data();
  for (int i = 0; i < 3; ++i) detail::pad_row(rows[i], w, 1, p + i * pw);
  const std::uint8_t* __restrict a = p;
  const std::uint8_t* __restrict b = p + pw;
  const std::uint8_t* __restrict c = p + 2 * pw;
  std::uint8_t* __restrict lo = lo_.data();
  std::uint8_t* __restrict mi = mid_.data();
  std::uint8_t* __restrict hi = hi_.data();
  // Sort each column once; it is shared by three windows.
  for (int x = 0; x < pw; ++x) {
    const std::uint8_t l1 = min8(a[x], b[x]), h1 = max8(a[x], b[x]);
    lo[x] = min8(l1, c[x]);
    hi[x] = max8(h1, c[x]);
    mi[x] = max8(l1, min8(h1, c[x]));
  }
  // Median of 9 = med3(max of the lows, median of the mids, min of the highs).
  for (int x = 0; x < w; ++x) {
    const std::uint8_t maxlo = max8(max8(lo[x], lo[x + 1]), lo[x + 2]);
    const std::uint8_t minhi = min8(min8(hi[x], hi[x + 1]), hi[x + 2]);
    out[x] = med3(maxlo, med3(mi[x], mi[x + 1], mi[x + 2]), minhi);
  }
}

void MedianRowKernel::run_generic(const std::uint8_t* const* rows, std::uint8_t* out) {
  const int w = width_;
  const int r = k_ / 2;
  const int pw = w + k_ - 1;
  std::uint8_t* p = padded_.data();
  for (int i = 0; i < k_; ++i) detail::pad_row(rows[i], w, r, p + i * pw);
  const int n = k_ * k_;
  std::array<std::uint8_t, 49> win{};
  for (int x = 0; x < w; ++x) {
    int m = 0;
    for (int i = 0; i < k_; ++i) {
      for (int j = 0; j < k_; ++j) win[m++] = p[i * pw + x + j];
    }
    std::nth_element(win.begin(), win.begin() + n / 2, win.begin() + n);
    out[x] = win[n / 2];
  }
}

void median_filter(const Image8& in, const MedianParams& p, Image8& out) {
  MedianRowKernel kernel(p, in.width);
  detail::run_window_frame(in, p.size, kernel, out);
}

Image8 median_filter(const Image8& in, const MedianParams& p) {
  Image8 out;
  median_filter(in, p, out);
  return out;
}

}  // namespace stereovp::kernels
