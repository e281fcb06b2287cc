#include "models/kernels/sgbm.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace stereovp::kernels {

namespace {

constexpr std::uint8_t kFar = 255;  // beyond the range ends: never the minimum (every L_r < 125)

// The N costs of one pixel live at v[0..N-1] of a vector with kFar at v[-1]
// and v[N], so d-1 and d+1 need no tests at the ends of the range.
struct Layout {
  int n, stride, width;
  std::size_t at(int x) const { return static_cast<std::size_t>(x) * stride + 1; }
};

// Bit count of a byte from shifts, masks and adds only, so that the cost loop
// vectorises over 8-bit lanes (a popcnt instruction would keep it scalar).
inline std::uint8_t popcount8(std::uint8_t v) {
  v = static_cast<std::uint8_t>(v - ((v >> 1) & 0x55));
  v = static_cast<std::uint8_t>((v & 0x33) + ((v >> 2) & 0x33));
  return static_cast<std::uint8_t>((v + (v >> 4)) & 0x0F);
}

// One direction's step: out = C + min(prev(d), prev(d+-1) + P1, min + P2) - min.
__attribute__((always_inline)) inline std::uint8_t aggregate(int n, const std::uint8_t* __restrict cost,
                                                             const std::uint8_t* __restrict prev, std::uint8_t prev_min,
                                                             std::uint8_t p1, std::uint8_t p2,
                                                             std::uint8_t* __restrict out) {
  const std::uint8_t jump = static_cast<std::uint8_t>(prev_min + p2);
  std::uint8_t m = kFar;
  for (int d = 0; d < n; ++d) {
    const std::uint8_t side = std::min(prev[d - 1], prev[d + 1]);
    const unsigned bent = static_cast<unsigned>(side) + p1;
    const std::uint8_t step = static_cast<std::uint8_t>(bent > 255u ? 255u : bent);
    const std::uint8_t best = std::min(std::min(prev[d], step), jump);
    const std::uint8_t v = static_cast<std::uint8_t>(cost[d] + best - prev_min);
    out[d] = v;
    m = std::min(m, v);
  }
  return m;
}

__attribute__((always_inline)) inline std::uint8_t copy_cost(int n, const std::uint8_t* __restrict cost,
                                                             std::uint8_t* __restrict out) {
  std::uint8_t m = kFar;
  for (int d = 0; d < n; ++d) {
    out[d] = cost[d];
    m = std::min(m, cost[d]);
  }
  return m;
}

struct Penalties {
  std::uint8_t p1, p2;
  int directions;
};

// Buffers of one stream: the previous row's costs of the directions from
// above (updated in place as the row is swept) and one pixel's temporaries.
struct Rows {
  std::vector<std::uint8_t> up_left, up, up_right;  // width vectors each
  std::vector<std::uint8_t> min_up_left, min_up, min_up_right;
  std::vector<std::uint8_t> cost, left, left_next, saved, saved_next, up_new;  // one vector each
  std::vector<std::uint8_t> right_reversed[3];  // bytes 0..2 of the right codes, x descending, N zeros after
  std::vector<std::uint16_t> sum;
  std::vector<std::uint8_t> out;
};

// Aggregates one census row (`first`: the top row, nothing above it).
__attribute__((always_inline)) inline void sgm_row(const Layout& g, const Penalties& pen, bool first,
                                                   const std::uint64_t* __restrict lc, const std::uint64_t* __restrict rc,
                                                   Rows& b) {
  const int n = g.n, w = g.width;
  std::uint8_t* __restrict r0 = b.right_reversed[0].data();
  std::uint8_t* __restrict r1 = b.right_reversed[1].data();
  std::uint8_t* __restrict r2 = b.right_reversed[2].data();
  for (int i = 0; i < w; ++i) {
    const std::uint64_t code = rc[w - 1 - i];
    r0[i] = static_cast<std::uint8_t>(code), r1[i] = static_cast<std::uint8_t>(code >> 8);
    r2[i] = static_cast<std::uint8_t>(code >> 16);
  }
  std::uint8_t* __restrict cost = b.cost.data() + 1;
  std::uint16_t* __restrict sum = b.sum.data();
  std::uint8_t left_min = 0, saved_min = 0;
  for (int x = 0; x < w; ++x) {
    const std::uint8_t l0 = static_cast<std::uint8_t>(lc[x]), l1 = static_cast<std::uint8_t>(lc[x] >> 8);
    const std::uint8_t l2 = static_cast<std::uint8_t>(lc[x] >> 16);
    const std::size_t at = static_cast<std::size_t>(w - 1 - x);  // [at + d] = R(x - d), 0 left of the image
    const std::uint8_t *__restrict q0 = r0 + at, *__restrict q1 = r1 + at, *__restrict q2 = r2 + at;
    for (int d = 0; d < n; ++d)
      cost[d] = static_cast<std::uint8_t>(popcount8(l0 ^ q0[d]) + popcount8(l1 ^ q1[d]) + popcount8(l2 ^ q2[d]));

    std::uint8_t* lnext = b.left_next.data() + 1;
    const std::uint8_t m0 = x == 0 ? copy_cost(n, cost, lnext)
                                   : aggregate(n, cost, b.left.data() + 1, left_min, pen.p1, pen.p2, lnext);
    for (int d = 0; d < n; ++d) sum[d] = lnext[d];
    left_min = m0;

    std::uint8_t* ul = b.up_left.data() + g.at(x);
    std::uint8_t* keep = b.saved_next.data() + 1;
    std::memcpy(keep, ul, static_cast<std::size_t>(n));  // the row above at x: up-left of x+1
    const std::uint8_t keep_min = b.min_up_left[x];
    const std::uint8_t m1 = first || x == 0 ? copy_cost(n, cost, ul)
                                            : aggregate(n, cost, b.saved.data() + 1, saved_min, pen.p1, pen.p2, ul);
    b.min_up_left[x] = m1;
    saved_min = keep_min;
    for (int d = 0; d < n; ++d) sum[d] = static_cast<std::uint16_t>(sum[d] + ul[d]);

    if (pen.directions >= 3) {
      std::uint8_t* u = b.up.data() + g.at(x);
      std::uint8_t* fresh = b.up_new.data() + 1;
      const std::uint8_t m2 = first ? copy_cost(n, cost, fresh)
                                    : aggregate(n, cost, u, b.min_up[x], pen.p1, pen.p2, fresh);
      std::memcpy(u, fresh, static_cast<std::size_t>(n));
      b.min_up[x] = m2;
      for (int d = 0; d < n; ++d) sum[d] = static_cast<std::uint16_t>(sum[d] + u[d]);
    }
    if (pen.directions >= 4) {
      std::uint8_t* ur = b.up_right.data() + g.at(x);
      const std::uint8_t m3 = first || x == w - 1
                                  ? copy_cost(n, cost, ur)
                                  : aggregate(n, cost, ur + g.stride, b.min_up_right[x + 1], pen.p1, pen.p2, ur);
      b.min_up_right[x] = m3;
      for (int d = 0; d < n; ++d) sum[d] = static_cast<std::uint16_t>(sum[d] + ur[d]);
    }

    std::uint32_t best = 0xFFFFFFFFu;
    for (int d = 0; d < n; ++d) best = std::min(best, (std::uint32_t{sum[d]} << 8) | static_cast<std::uint32_t>(d));
    b.out[x] = static_cast<std::uint8_t>(best & 0xFF);
    std::swap(b.left, b.left_next);
    std::swap(b.saved, b.saved_next);
  }
}

using RowFn = void (*)(const Layout&, const Penalties&, bool, const std::uint64_t*, const std::uint64_t*, Rows&);

void row_generic(const Layout& g, const Penalties& p, bool first, const std::uint64_t* l, const std::uint64_t* r,
                 Rows& b) {
  sgm_row(g, p, first, l, r, b);
}

#ifdef STEREOVP_X86_CLONES
__attribute__((target("avx2"))) void row_avx2(const Layout& g, const Penalties& p, bool first,
                                              const std::uint64_t* l, const std::uint64_t* r, Rows& b) {
  sgm_row(g, p, first, l, r, b);
}
#endif

RowFn row_for(KernelIsa isa) {
#ifdef STEREOVP_X86_CLONES
  if (resolve_kernel_isa("SGBM", isa, {KernelIsa::Avx2}) == KernelIsa::Avx2) return row_avx2;
#else
  resolve_kernel_isa("SGBM", isa, {});
#endif
  return row_generic;
}

CensusParams census_params(const SgbmParams& p) {
  p.validate();
  CensusParams c;
  c.size = 5;
  c.border = CensusParams::Border::zero;
  return c;
}

}  // namespace

void SgbmParams::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("SGBM: " + what); };
  if (num_disparities < 2 || num_disparities > 256)
    fail("num_disparities " + std::to_string(num_disparities) + " must be in 2..256 (8-bit output)");
  if (directions < 2 || directions > 4) fail("directions " + std::to_string(directions) + " must be 2, 3 or 4");
  if (p2 > 100) fail("p2 " + std::to_string(p2) + " must be at most 100");
  if (p1 < 0 || p1 >= p2) fail("p1 " + std::to_string(p1) + " must be in 0..p2-1");
}

struct SgbmStream::Core {
  Core(const SgbmParams& p, int width, KernelIsa isa)
      : g{p.num_disparities, (p.num_disparities + 2 + 31) / 32 * 32, width},
        pen{static_cast<std::uint8_t>(p.p1), static_cast<std::uint8_t>(p.p2), p.directions}, row(row_for(isa)) {
    const std::size_t line = static_cast<std::size_t>(g.stride) * width, one = static_cast<std::size_t>(g.stride);
    for (auto* v : {&b.up_left, &b.up, &b.up_right}) v->assign(line, kFar);
    for (auto* v : {&b.min_up_left, &b.min_up, &b.min_up_right}) v->assign(static_cast<std::size_t>(width), 0);
    for (auto* v : {&b.cost, &b.left, &b.left_next, &b.saved, &b.saved_next, &b.up_new}) v->assign(one, kFar);
    for (auto& plane : b.right_reversed) plane.assign(static_cast<std::size_t>(width + g.n), 0);
    b.sum.assign(one, 0);
    b.out.assign(static_cast<std::size_t>(width), 0);
  }

  const std::uint8_t* add(const std::uint64_t* left, const std::uint64_t* right) {
    row(g, pen, rows++ == 0, left, right, b);
    return b.out.data();
  }

  Layout g;
  Penalties pen;
  RowFn row;
  Rows b;
  int rows = 0;
};

SgbmStream::SgbmStream(const SgbmParams& p, int width, KernelIsa isa)
    : left_(census_params(p), width, detail::VerticalBorder::zero),
      right_(census_params(p), width, detail::VerticalBorder::zero), core_(std::make_unique<Core>(p, width, isa)) {}

SgbmStream::~SgbmStream() = default;
SgbmStream::SgbmStream(SgbmStream&&) noexcept = default;

const std::uint8_t* SgbmStream::push(const std::uint8_t* left, const std::uint8_t* right) {
  const std::uint64_t* l = left_.push(left);
  const std::uint64_t* r = right_.push(right);
  return l && r ? core_->add(l, r) : nullptr;
}

const std::uint8_t* SgbmStream::flush() {
  const std::uint64_t* l = left_.flush();
  const std::uint64_t* r = right_.flush();
  if (l && r) return core_->add(l, r);
  core_->rows = 0;
  return nullptr;
}

Image8 sgbm(const Image8& left, const Image8& right, const SgbmParams& p, KernelIsa isa) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("SGBM: left and right images differ in size");
  SgbmStream stream(p, left.width, isa);
  Image8 out(left.width, left.height);
  int y = 0;
  auto take = [&](const std::uint8_t* line) { std::copy(line, line + left.width, out.row(y++)); };
  for (int row = 0; row < left.height; ++row)
    if (const std::uint8_t* line = stream.push(left.row(row), right.row(row))) take(line);
  while (const std::uint8_t* line = stream.flush()) take(line);
  return out;
}

}  // namespace stereovp::kernels
