#include "models/kernels/correlation.h"

#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

// Portable popcount from shifts, masks and adds only, so the loop vectorises
// on any SIMD width (scalar popcnt would keep it scalar).
struct SwarPopcount {
  static std::uint64_t count(std::uint64_t v) {
    v = v - ((v >> 1) & 0x5555555555555555ULL);
    v = (v & 0x3333333333333333ULL) + ((v >> 2) & 0x3333333333333333ULL);
    v = (v + (v >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    v += v >> 8;
    v += v >> 16;
    v += v >> 32;
    return v & 0x7F;
  }
};

// With AVX-512 VPOPCNTDQ the compiler turns this into a vector popcount.
struct BuiltinPopcount {
  static std::uint64_t count(std::uint64_t v) {
    return static_cast<std::uint64_t>(__builtin_popcountll(v));
  }
};

// The cost of (left x+d, right x) is candidate d of both left pixel x+d and
// right pixel x, so each cost is computed once. Packing key = cost << 8 | d
// makes WTA a branchless min, and the min of keys prefers the smaller d on
// equal cost: the tie rule holds whatever order the candidates are visited in.
template <typename Popcount>
__attribute__((always_inline)) inline void correlation_keys(
    const std::uint64_t* __restrict left, const std::uint64_t* __restrict right, int w, int dmax,
    std::uint16_t* __restrict best_lr, std::uint16_t* __restrict best_rl) {
  for (int x = 0; x < w; ++x) best_lr[x] = best_rl[x] = 0xFFFF;
  for (int d = 0; d <= dmax; ++d) {
    const std::uint64_t* __restrict l = left + d;
    std::uint16_t* __restrict blr = best_lr + d;
    const std::uint16_t dv = static_cast<std::uint16_t>(d);
    for (int x = 0; x < w - d; ++x) {
      const auto cost = static_cast<std::uint16_t>(Popcount::count(l[x] ^ right[x]));
      const auto key = static_cast<std::uint16_t>((cost << 8) | dv);
      blr[x] = key < blr[x] ? key : blr[x];
      best_rl[x] = key < best_rl[x] ? key : best_rl[x];
    }
  }
}

void keys_generic(const std::uint64_t* l, const std::uint64_t* r, int w, int dmax,
                  std::uint16_t* blr, std::uint16_t* brl) {
  correlation_keys<SwarPopcount>(l, r, w, dmax, blr, brl);
}

#ifdef STEREOVP_X86_CLONES
__attribute__((target("avx2"))) void keys_avx2(const std::uint64_t* l, const std::uint64_t* r,
                                               int w, int dmax, std::uint16_t* blr,
                                               std::uint16_t* brl) {
  correlation_keys<SwarPopcount>(l, r, w, dmax, blr, brl);
}

__attribute__((target("avx512f,avx512bw,avx512vl,avx512vpopcntdq,popcnt"))) void keys_avx512(
    const std::uint64_t* l, const std::uint64_t* r, int w, int dmax, std::uint16_t* blr,
    std::uint16_t* brl) {
  correlation_keys<BuiltinPopcount>(l, r, w, dmax, blr, brl);
}
#endif

}  // namespace

void CorrelationParams::validate() const {
  if (max_disparity < 0 || max_disparity > 254) {
    throw std::invalid_argument("correlation: max disparity " + std::to_string(max_disparity) +
                                " must be in 0..254 (D+1 is the 8-bit invalid value)");
  }
}

CorrelationRowKernel::CorrelationRowKernel(const CorrelationParams& p, int width,
                                           CorrelationIsa isa)
    : max_d_((p.validate(), p.max_disparity)), width_(width), keys_(keys_generic),
      best_lr_(static_cast<std::size_t>(width > 0 ? width : 0)),
      best_rl_(static_cast<std::size_t>(width > 0 ? width : 0)) {
  if (width < 1) throw std::invalid_argument("correlation: line width must be at least 1");
#ifdef STEREOVP_X86_CLONES
  switch (resolve_kernel_isa("correlation", isa, {CorrelationIsa::Avx512Popcnt, CorrelationIsa::Avx2})) {
    case CorrelationIsa::Avx512Popcnt: keys_ = keys_avx512; break;
    case CorrelationIsa::Avx2: keys_ = keys_avx2; break;
    default: break;
  }
#else
  resolve_kernel_isa("correlation", isa, {});
#endif
}

void CorrelationRowKernel::operator()(const std::uint64_t* left, const std::uint64_t* right,
                                      std::uint8_t* lr, std::uint8_t* rl) {
  const int dmax = max_d_ < width_ - 1 ? max_d_ : width_ - 1;
  keys_(left, right, width_, dmax, best_lr_.data(), best_rl_.data());
  for (int x = 0; x < width_; ++x) {
    lr[x] = static_cast<std::uint8_t>(best_lr_[x] & 0xFF);
    rl[x] = static_cast<std::uint8_t>(best_rl_[x] & 0xFF);
  }
}

void correlate(const CensusImage& left, const CensusImage& right, const CorrelationParams& p,
               DisparityPair& out, CorrelationIsa isa) {
  if (left.width != right.width || left.height != right.height) {
    throw std::invalid_argument("correlation: left and right census images differ in size");
  }
  CorrelationRowKernel kernel(p, left.width, isa);
  out.left_to_right.resize(left.width, left.height);
  out.right_to_left.resize(left.width, left.height);
  for (int y = 0; y < left.height; ++y) {
    kernel(left.row(y), right.row(y), out.left_to_right.row(y), out.right_to_left.row(y));
  }
}

DisparityPair correlate(const CensusImage& left, const CensusImage& right,
                        const CorrelationParams& p, CorrelationIsa isa) {
  DisparityPair out;
  correlate(left, right, p, out, isa);
  return out;
}

CorrelationStream::CorrelationStream(const CorrelationParams& p, int width)
    : kernel_(p, width), lr_(static_cast<std::size_t>(width > 0 ? width : 0)),
      rl_(static_cast<std::size_t>(width > 0 ? width : 0)) {}

CorrelationStream::Lines CorrelationStream::push(const std::uint64_t* left_line,
                                                 const std::uint64_t* right_line) {
  kernel_(left_line, right_line, lr_.data(), rl_.data());
  return Lines{lr_.data(), rl_.data()};
}

}  // namespace stereovp::kernels
