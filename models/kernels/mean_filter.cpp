#include "models/kernels/mean_filter.h"

namespace stereovp::kernels {

MeanDivider mean_divider(int size) {
  const std::uint32_t kk = static_cast<std::uint32_t>(size * size);
  // Largest numerator is 255*kk + (kk-1)/2 < 256*kk; with 2^S >= 256*kk*kk the
  // error of M = ceil(2^S/kk) is below 2^S/(256*kk) and the quotient is exact.
  unsigned shift = 0;
  while ((std::uint64_t{1} << shift) < std::uint64_t{256} * kk * kk) ++shift;
  const std::uint64_t m = ((std::uint64_t{1} << shift) + kk - 1) / kk;
  return MeanDivider{static_cast<std::uint32_t>(m), shift, (kk - 1) / 2};
}

MeanRowKernel::MeanRowKernel(const MeanParams& p, int width)
    : k_((p.validate(), detail::check_width("mean filter", width), p.size)), width_(width),
      div_(mean_divider(p.size)),
      colsum_(static_cast<std::size_t>(width + p.size - 1)),
      hsum_(static_cast<std::size_t>(width)) {}

void MeanRowKernel::operator()(const std::uint8_t* const* rows, std::uint8_t* out) {
  const int r = k_ / 2;
  const int w = width_;
  std::uint16_t* __restrict cs = colsum_.data() + r;
  // Vertical sums first: k passes the compiler vectorises.
  for (int x = 0; x < w; ++x) cs[x] = rows[0][x];
  for (int i = 1; i < k_; ++i) {
    const std::uint8_t* __restrict src = rows[i];
    for (int x = 0; x < w; ++x) cs[x] = static_cast<std::uint16_t>(cs[x] + src[x]);
  }
  // Replicating the edge column sum is the same as replicating edge pixels.
  for (int j = 1; j <= r; ++j) {
    cs[-j] = cs[0];
    cs[w - 1 + j] = cs[w - 1];
  }
  // Horizontal sums in place of a per-pixel inner loop: one vectorised pass
  // per window column, then the multiply-shift in 32-bit lanes.
  const std::uint16_t* __restrict base = colsum_.data();
  std::uint16_t* __restrict hs = hsum_.data();
  for (int x = 0; x < w; ++x) hs[x] = base[x];
  for (int j = 1; j < k_; ++j) {
    for (int x = 0; x < w; ++x) hs[x] = static_cast<std::uint16_t>(hs[x] + base[x + j]);
  }
  const std::uint32_t m = div_.multiplier, rnd = div_.rounding;
  const unsigned s = div_.shift;
  for (int x = 0; x < w; ++x) out[x] = static_cast<std::uint8_t>(((hs[x] + rnd) * m) >> s);
}

void mean_filter(const Image8& in, const MeanParams& p, Image8& out) {
  MeanRowKernel kernel(p, in.width);
  detail::run_window_frame(in, p.size, kernel, out);
}

Image8 mean_filter(const Image8& in, const MeanParams& p) {
  Image8 out;
  mean_filter(in, p, out);
  return out;
}

}  // namespace stereovp::kernels
