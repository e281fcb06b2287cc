#include "models/kernels/census.h"

namespace stereovp::kernels {

CensusRowKernel::CensusRowKernel(const CensusParams& p, int width)
    : n_((p.validate(), detail::check_width("census", width), p.size)), width_(width),
      zero_border_(p.border == CensusParams::Border::zero),
      padded_(static_cast<std::size_t>(p.size) * (width + p.size - 1)),
      acc_(static_cast<std::size_t>(width)) {}

void CensusRowKernel::operator()(const std::uint8_t* const* rows, std::uint64_t* out) {
  const int r = n_ / 2;
  const int w = width_;
  const int pw = w + n_ - 1;
  for (int i = 0; i < n_; ++i) {
    std::uint8_t* dst = padded_.data() + i * pw;
    detail::pad_row(rows[i], w, r, dst);
    if (zero_border_) {
      std::fill(dst, dst + r, 0);
      std::fill(dst + r + w, dst + pw, 0);
    }
  }
  const std::uint8_t* __restrict centre = rows[r];
  std::uint8_t* __restrict acc = acc_.data();
  std::uint64_t* __restrict code = out;
  for (int x = 0; x < w; ++x) code[x] = 0;
  // n*n-1 = (n-1)(n+1) is a multiple of 8 for odd n, so the bits are collected
  // a byte at a time in 8-bit lanes (wide SIMD) and appended to the 64-bit
  // code once per byte. Raster order, first neighbour shifted furthest: MSB first.
  int m = 0;
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (i == r && j == r) continue;
      const std::uint8_t* __restrict nb = padded_.data() + i * pw + j;
      for (int x = 0; x < w; ++x) {
        acc[x] = static_cast<std::uint8_t>((acc[x] << 1) | (nb[x] < centre[x] ? 1 : 0));
      }
      if (++m % 8 == 0) {
        for (int x = 0; x < w; ++x) code[x] = (code[x] << 8) | acc[x];
      }
    }
  }
}

void census_transform(const Image8& in, const CensusParams& p, CensusImage& out) {
  CensusRowKernel kernel(p, in.width);
  detail::run_window_frame(in, p.size, kernel, out, p.vertical_border());
}

CensusImage census_transform(const Image8& in, const CensusParams& p) {
  CensusImage out;
  census_transform(in, p, out);
  return out;
}

}  // namespace stereovp::kernels
