#include "models/kernels/stereo_bm.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

// Candidates are indexed k = minD+N-1-D, so that for column x the right-image
// pixels of k = 0..N-1 are contiguous (x-D increases with k): the inner loops
// run over k with unit stride. The smallest k on a tie is the largest D.
struct Geometry {
  int n, np, r, x0, w1;  // candidates, padded row of sums, radius, first column with every candidate, columns from it
};

inline std::uint8_t absdiff(std::uint8_t a, std::uint8_t b) {
  return static_cast<std::uint8_t>(a > b ? a - b : b - a);
}

// Column sums of one prefiltered line pair added (and, once the window is
// full, those of the line leaving it subtracted): cs[xi][k] += |L(x0+xi) - R(xi+k)|.
template <bool Subtract>
__attribute__((always_inline)) inline void update_columns(const Geometry& g, std::uint16_t* __restrict cs,
                                                          const std::uint8_t* __restrict la,
                                                          const std::uint8_t* __restrict ra,
                                                          const std::uint8_t* __restrict ls,
                                                          const std::uint8_t* __restrict rs) {
  for (int xi = 0; xi < g.w1; ++xi) {
    std::uint16_t* __restrict c = cs + static_cast<std::size_t>(xi) * g.np;
    const std::uint8_t l = la[g.x0 + xi];
    const std::uint8_t* __restrict rr = ra + xi;
    if (Subtract) {
      const std::uint8_t lo = ls[g.x0 + xi];
      const std::uint8_t* __restrict ro = rs + xi;
      for (int k = 0; k < g.n; ++k)
        c[k] = static_cast<std::uint16_t>(c[k] + absdiff(l, rr[k]) - absdiff(lo, ro[k]));
    } else {
      for (int k = 0; k < g.n; ++k) c[k] = static_cast<std::uint16_t>(c[k] + absdiff(l, rr[k]));
    }
  }
}

struct Decision {
  int uniqueness, texture, min_disparity;
};

// Winner, uniqueness and sub-pixel step of one pixel from its N SADs.
__attribute__((always_inline)) inline std::uint16_t decide(const Geometry& g, const Decision& d,
                                                           const std::uint16_t* __restrict sad) {
  std::uint32_t best = 0xFFFFFFFFu;
  for (int k = 0; k < g.n; ++k) {
    const std::uint32_t key = (std::uint32_t{sad[k]} << 16) | static_cast<std::uint32_t>(k);
    best = key < best ? key : best;
  }
  const int kmin = static_cast<int>(best & 0xFFFF);
  const int smin = static_cast<int>(best >> 16);
  if (d.uniqueness > 0) {
    const std::int64_t thresh = smin + std::int64_t{smin} * d.uniqueness / 100;
    int within = 0;
    for (int k = 0; k < g.n; ++k) within += sad[k] <= thresh ? 1 : 0;
    int near = 0;
    for (int k = std::max(0, kmin - 1); k <= std::min(g.n - 1, kmin + 1); ++k) near += sad[k] <= thresh ? 1 : 0;
    if (within > near) return 0;
  }
  // p = SAD(D-1) is candidate k+1, n = SAD(D+1) is k-1; mirrored at the ends.
  const int p = kmin + 1 < g.n ? sad[kmin + 1] : sad[kmin - 1];
  const int n = kmin > 0 ? sad[kmin - 1] : sad[kmin + 1];
  const int curv = p + n - 2 * smin + (p > n ? p - n : n - p);
  const int delta = curv != 0 ? (p - n) * 256 / curv : 0;
  const int disparity = d.min_disparity + g.n - 1 - kmin;
  return static_cast<std::uint16_t>((disparity * 256 + delta + 15) >> 4);
}

// One disparity line from the column sums of the window's rows: box sums
// slide along x; columns without every candidate or window stay 0.
__attribute__((always_inline)) inline void output_line(const Geometry& g, const Decision& d,
                                                       const std::uint16_t* __restrict cs,
                                                       const std::int32_t* __restrict tex,
                                                       std::uint16_t* __restrict sad, std::uint16_t* __restrict out) {
  const int span = 2 * g.r + 1;
  for (int k = 0; k < g.n; ++k) sad[k] = 0;
  std::int32_t tsum = 0;
  for (int xi = 0; xi < span; ++xi) {
    const std::uint16_t* __restrict c = cs + static_cast<std::size_t>(xi) * g.np;
    for (int k = 0; k < g.n; ++k) sad[k] = static_cast<std::uint16_t>(sad[k] + c[k]);
    tsum += tex[xi];
  }
  for (int xi = g.r; xi + g.r < g.w1; ++xi) {
    if (xi > g.r) {
      const std::uint16_t* __restrict in = cs + static_cast<std::size_t>(xi + g.r) * g.np;
      const std::uint16_t* __restrict gone = cs + static_cast<std::size_t>(xi - g.r - 1) * g.np;
      for (int k = 0; k < g.n; ++k) sad[k] = static_cast<std::uint16_t>(sad[k] + in[k] - gone[k]);
      tsum += tex[xi + g.r] - tex[xi - g.r - 1];
    }
    out[g.x0 + xi] = tsum < d.texture ? 0 : decide(g, d, sad);
  }
}

using UpdateFn = void (*)(const Geometry&, std::uint16_t*, const std::uint8_t*, const std::uint8_t*,
                          const std::uint8_t*, const std::uint8_t*);
using OutputFn = void (*)(const Geometry&, const Decision&, const std::uint16_t*, const std::int32_t*,
                          std::uint16_t*, std::uint16_t*);

struct Loops {
  UpdateFn add, add_subtract;
  OutputFn output;
};

void add_generic(const Geometry& g, std::uint16_t* cs, const std::uint8_t* la, const std::uint8_t* ra,
                 const std::uint8_t* ls, const std::uint8_t* rs) {
  update_columns<false>(g, cs, la, ra, ls, rs);
}
void add_subtract_generic(const Geometry& g, std::uint16_t* cs, const std::uint8_t* la, const std::uint8_t* ra,
                          const std::uint8_t* ls, const std::uint8_t* rs) {
  update_columns<true>(g, cs, la, ra, ls, rs);
}
void output_generic(const Geometry& g, const Decision& d, const std::uint16_t* cs, const std::int32_t* tex,
                    std::uint16_t* sad, std::uint16_t* out) {
  output_line(g, d, cs, tex, sad, out);
}

#ifdef STEREOVP_X86_CLONES
__attribute__((target("avx2"))) void add_avx2(const Geometry& g, std::uint16_t* cs, const std::uint8_t* la,
                                              const std::uint8_t* ra, const std::uint8_t* ls,
                                              const std::uint8_t* rs) {
  update_columns<false>(g, cs, la, ra, ls, rs);
}
__attribute__((target("avx2"))) void add_subtract_avx2(const Geometry& g, std::uint16_t* cs, const std::uint8_t* la,
                                                       const std::uint8_t* ra, const std::uint8_t* ls,
                                                       const std::uint8_t* rs) {
  update_columns<true>(g, cs, la, ra, ls, rs);
}
__attribute__((target("avx2"))) void output_avx2(const Geometry& g, const Decision& d, const std::uint16_t* cs,
                                                 const std::int32_t* tex, std::uint16_t* sad, std::uint16_t* out) {
  output_line(g, d, cs, tex, sad, out);
}
#endif

Loops loops_for(KernelIsa isa) {
#ifdef STEREOVP_X86_CLONES
  if (resolve_kernel_isa("stereo BM", isa, {KernelIsa::Avx2}) == KernelIsa::Avx2)
    return {add_avx2, add_subtract_avx2, output_avx2};
#else
  resolve_kernel_isa("stereo BM", isa, {});
#endif
  return {add_generic, add_subtract_generic, output_generic};
}

XSobelParams prefilter_params(const StereoBMParams& p) {
  p.validate();
  XSobelParams x;
  x.pre_filter_cap = p.pre_filter_cap;
  x.rows = XSobelParams::Rows::xf;
  return x;
}

}  // namespace

void StereoBMParams::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("stereo BM: " + what); };
  if (window % 2 == 0 || window < 5 || window > 21) fail("window " + std::to_string(window) + " must be odd and in 5..21");
  if (num_disparities < 2 || num_disparities > 1024) fail("num_disparities " + std::to_string(num_disparities) + " must be in 2..1024");
  if (min_disparity < 0 || min_disparity + num_disparities > 4096)
    fail("min_disparity " + std::to_string(min_disparity) + " must be >= 0 with min_disparity + num_disparities <= 4096 (Q12.4)");
  if (pre_filter_cap < 1 || pre_filter_cap > 63) fail("pre_filter_cap " + std::to_string(pre_filter_cap) + " must be in 1..63");
  if (uniqueness_ratio < 0) fail("uniqueness_ratio must not be negative");
  if (texture_threshold < 0) fail("texture_threshold must not be negative");
}

/// Line buffers, column sums and the row loops of one stream.
struct StereoBMStream::Core {
  Core(const StereoBMParams& p, int width, KernelIsa isa)
      : w(p.window), width(width), cap(p.pre_filter_cap), loops(loops_for(isa)),
        decision{p.uniqueness_ratio, p.texture_threshold, p.min_disparity} {
    g.n = p.num_disparities;
    g.np = (g.n + 15) / 16 * 16;
    g.r = w / 2;
    g.x0 = p.min_disparity + g.n - 1;
    g.w1 = std::max(0, width - g.x0);
    ring_l.resize(static_cast<std::size_t>(w + 1) * width);
    ring_r.resize(ring_l.size());
    colsums.resize(static_cast<std::size_t>(g.w1) * g.np);
    texture.resize(static_cast<std::size_t>(g.w1));
    sad.resize(static_cast<std::size_t>(g.np));
    out.resize(static_cast<std::size_t>(width));
  }

  std::uint8_t* slot(std::vector<std::uint8_t>& ring, int row) {
    return ring.data() + static_cast<std::size_t>(row % (w + 1)) * width;
  }

  // A prefiltered line pair enters the window; returns the line it completes.
  const std::uint16_t* add(const std::uint8_t* l, const std::uint8_t* r) {
    const int row = rows_in++;
    std::memcpy(slot(ring_l, row), l, static_cast<std::size_t>(width));
    std::memcpy(slot(ring_r, row), r, static_cast<std::size_t>(width));
    const std::uint8_t* la = slot(ring_l, row);
    const std::uint8_t* ra = slot(ring_r, row);
    if (row >= w) {
      const std::uint8_t* ls = slot(ring_l, row - w);
      loops.add_subtract(g, colsums.data(), la, ra, ls, slot(ring_r, row - w));
      for (int xi = 0; xi < g.w1; ++xi) texture[xi] += texture_of(la[g.x0 + xi]) - texture_of(ls[g.x0 + xi]);
    } else {
      loops.add(g, colsums.data(), la, ra, nullptr, nullptr);
      for (int xi = 0; xi < g.w1; ++xi) texture[xi] += texture_of(la[g.x0 + xi]);
    }
    if (row < g.r) return nullptr;
    std::fill(out.begin(), out.end(), 0);
    const bool some_column = g.w1 >= 2 * g.r + 1;  // a window with every candidate fits
    if (row >= 2 * g.r && some_column) loops.output(g, decision, colsums.data(), texture.data(), sad.data(), out.data());
    return out.data();
  }

  const std::uint16_t* zero_line() {
    std::fill(out.begin(), out.end(), 0);
    return out.data();
  }

  void reset() {
    rows_in = 0;
    std::fill(colsums.begin(), colsums.end(), 0);
    std::fill(texture.begin(), texture.end(), 0);
  }

  std::int32_t texture_of(std::uint8_t v) const { return v > cap ? v - cap : cap - v; }

  int w, width, cap;
  Geometry g{};
  Loops loops;
  Decision decision;
  int rows_in = 0;
  std::vector<std::uint8_t> ring_l, ring_r;
  std::vector<std::uint16_t> colsums, sad, out;
  std::vector<std::int32_t> texture;
};

StereoBMStream::StereoBMStream(const StereoBMParams& p, int width, KernelIsa isa)
    : left_(prefilter_params(p), width), right_(prefilter_params(p), width),
      core_(std::make_unique<Core>(p, width, isa)) {}

StereoBMStream::~StereoBMStream() = default;
StereoBMStream::StereoBMStream(StereoBMStream&&) noexcept = default;

const std::uint16_t* StereoBMStream::prefiltered(const std::uint8_t* left, const std::uint8_t* right) {
  return left && right ? core_->add(left, right) : nullptr;
}

const std::uint16_t* StereoBMStream::push(const std::uint8_t* left, const std::uint8_t* right) {
  ++rows_pushed_;
  const std::uint8_t* l = left_.push(left);
  return prefiltered(l, right_.push(right));
}

// The prefilter's last lines, then the r invalid bottom lines (fewer in a
// frame shorter than r).
const std::uint16_t* StereoBMStream::flush() {
  if (!flushing_) {
    flushing_ = true;
    tail_ = std::min(core_->g.r, rows_pushed_);
  }
  for (;;) {
    const std::uint8_t* l = left_.flush();
    const std::uint8_t* r = right_.flush();
    if (!l || !r) break;
    if (const std::uint16_t* line = core_->add(l, r)) return line;
  }
  if (tail_ > 0) {
    --tail_;
    return core_->zero_line();
  }
  flushing_ = false;
  rows_pushed_ = 0;
  core_->reset();
  return nullptr;
}

Image16 stereo_bm(const Image8& left, const Image8& right, const StereoBMParams& p, KernelIsa isa) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("stereo BM: left and right images differ in size");
  StereoBMStream stream(p, left.width, isa);
  Image16 out(left.width, left.height);
  int y = 0;
  auto take = [&](const std::uint16_t* line) { std::copy(line, line + left.width, out.row(y++)); };
  for (int row = 0; row < left.height; ++row)
    if (const std::uint16_t* line = stream.push(left.row(row), right.row(row))) take(line);
  while (const std::uint16_t* line = stream.flush()) take(line);
  return out;
}

}  // namespace stereovp::kernels
