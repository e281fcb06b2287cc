#include "models/kernels/rectify_map.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

__extension__ typedef __int128 Wide;  // exact products of the fixed-point words
__extension__ typedef unsigned __int128 UWide;
constexpr int kFrac = 20;             // ap_fixed<32,12>: the input words

// GCC shifts negative integers arithmetically: v >> n is floor(v / 2^n).
Wide floor_shift(Wide v, int n) { return v >> n; }
// v x 2^n: a left shift of a negative value is undefined before C++20.
Wide shl(Wide v, int n) { return v * (Wide{1} << n); }
Wide floor_div(Wide a, Wide b) {
  const Wide q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

// The kernel's internal type, xf's FRAMET: ap_fixed<32,12> (or the wide
// variant's <48,16>): truncation towards minus infinity, wrap.
struct Frame {
  int width, frac;
  Wide one() const { return Wide{1} << frac; }
  Wide wrap(Wide v) const {  // an exact value with `frac` fractional bits: keep `width` bits, sign-extend
    const int drop = 128 - width;
    return static_cast<Wide>(static_cast<UWide>(v) << drop) >> drop;
  }
  Wide operator()(Wide product) const { return wrap(floor_shift(product, frac)); }  // a product of two frame values
  Wide from_input(Wide q20) const { return wrap(shl(q20, frac - kFrac)); }          // a Q12.20 word
};

int bits_of(int v) {
  int n = 0;
  while (v > 0) {
    ++n;
    v >>= 1;
  }
  return n > 0 ? n : 1;
}

// ap_fixed<1+B+frac, 1+B, AP_RND, AP_SAT> from a value with `from` fractional bits, as a float.
float to_map(Wide v, int from, int frac, int int_bits) {
  const int drop = from - frac;
  Wide raw = floor_shift(v + (Wide{1} << (drop - 1)), drop);
  const Wide limit = Wide{1} << (int_bits - 1 + frac);
  if (raw >= limit) raw = limit - 1;
  if (raw < -limit) raw = -limit;
  return static_cast<float>(std::ldexp(static_cast<double>(raw), -frac));
}

}  // namespace

void RectifyMapParams::validate() const {
  if (dist_coeffs != 4 && dist_coeffs != 5 && dist_coeffs != 8)
    throw std::invalid_argument("rectify map: dist_coeffs " + std::to_string(dist_coeffs) + " must be 4, 5 or 8");
  if (frac_bits < 1 || frac_bits > 16)
    throw std::invalid_argument("rectify map: frac_bits " + std::to_string(frac_bits) + " must be in 1..16");

  if (max_width < 1 || max_height < 1) throw std::invalid_argument("rectify map: the maximum size must be positive");
}

RectifyMapRows::RectifyMapRows(const RectifyMapInputs& in, const RectifyMapParams& p, int width)
    : in_(in), p_((p.validate(), p)), width_(width) {
  if (width < 1 || width > p.max_width)
    throw std::invalid_argument("rectify map: width " + std::to_string(width) + " must be in 1..max_width");
}

void RectifyMapRows::line(int i, float* mapx, float* mapy) const {
  const Frame f = p_.wide ? Frame{48, 32} : Frame{32, kFrac};
  const int ir_frac = p_.wide ? 30 : kFrac;
  const std::int32_t* ir = in_.inv_rotation;
  Wide k[8];  // k1 k2 p1 p2 k3 k4 k5 k6; those beyond dist_coeffs are 0
  for (int n = 0; n < 8; ++n) k[n] = n < p_.dist_coeffs ? f.from_input(in_.dist[n]) : 0;
  const Wide fx = f.from_input(in_.camera[0]), cx = f.from_input(in_.camera[2]);
  const Wide fy = f.from_input(in_.camera[4]), cy = f.from_input(in_.camera[5]);
  const Wide one = f.one();
  const int u_bits = 1 + bits_of(p_.max_width), v_bits = 1 + bits_of(p_.max_height);
  // iR row r at (j, i), in the frame type (xf: the sum is already Q12.20).
  auto row_sum = [&](int r, int j) {
    const Wide sum = Wide{i} * ir[3 * r + 1] + Wide{j} * ir[3 * r] + ir[3 * r + 2];
    return f.wrap(ir_frac > f.frac ? floor_shift(sum, ir_frac - f.frac) : shl(sum, f.frac - ir_frac));
  };
  for (int j = 0; j < width_; ++j) {
    const Wide xt = row_sum(0, j), yt = row_sum(1, j), w = row_sum(2, j);
    const Wide winv = p_.wide ? (w > 0 ? f.wrap(floor_div(one << f.frac, w)) : 0) : f.wrap(2 * one - w);
    const Wide x = f(xt * winv), y = f(yt * winv);
    const Wide x2t = x * x, y2t = y * y;
    const Wide xy2 = f(2 * x * y), r2 = f(x2t + y2t), x2 = f(x2t), y2 = f(y2t);
    Wide kr = f(f(f(k[4] * r2 + shl(k[1], f.frac)) * r2 + shl(k[0], f.frac)) * r2 + shl(one, f.frac));
    if (p_.dist_coeffs == 8) {
      const Wide t = f(f(f(k[7] * r2 + shl(k[6], f.frac)) * r2 + shl(k[5], f.frac)) * r2);
      kr = p_.wide ? (one + t > 0 ? f.wrap(floor_div(shl(kr, f.frac), one + t)) : 0) : f(kr * f.wrap(one - t));
    }
    const Wide u = f(x * kr) + f(k[2] * xy2) + f(k[3] * (2 * x2 + r2));
    const Wide v = f(y * kr) + f(k[2] * (r2 + 2 * y2)) + f(k[3] * xy2);
    mapx[j] = to_map(fx * u + shl(cx, f.frac), 2 * f.frac, p_.frac_bits, u_bits);
    mapy[j] = to_map(fy * v + shl(cy, f.frac), 2 * f.frac, p_.frac_bits, v_bits);
  }
}

RectifyMaps rectify_map(const RectifyMapInputs& in, const RectifyMapParams& p, int width, int height) {
  if (height < 1 || height > p.max_height)
    throw std::invalid_argument("rectify map: height " + std::to_string(height) + " must be in 1..max_height");
  RectifyMapRows rows(in, p, width);
  RectifyMaps maps{MapImage(width, height), MapImage(width, height)};
  for (int i = 0; i < height; ++i) rows.line(i, maps.x.row(i), maps.y.row(i));
  return maps;
}

}  // namespace stereovp::kernels
