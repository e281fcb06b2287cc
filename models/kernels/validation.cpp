#include "models/kernels/validation.h"

#include <stdexcept>
#include <string>

namespace stereovp::kernels {

void ValidationParams::validate() const {
  if (max_disparity < 0 || max_disparity > 254) {
    throw std::invalid_argument("validation: max disparity " + std::to_string(max_disparity) +
                                " must be in 0..254");
  }
  if (delta < 1 || delta > 255) {
    throw std::invalid_argument("validation: delta " + std::to_string(delta) +
                                " must be in 1..255");
  }
}

void validate_row(const std::uint8_t* lr, const std::uint8_t* rl, int width,
                  const ValidationParams& p, std::uint8_t* out) {
  const int dmax = p.max_disparity;
  const int delta = p.delta;
  const std::uint8_t invalid = p.invalid();
  // Branch-free: the lookup index is clamped and the range checks folded into
  // the keep condition, so the mispredicted branches of the naive form vanish.
  for (int x = 0; x < width; ++x) {
    const int d = lr[x];
    const int xr = x - d;
    const int e = rl[xr < 0 ? 0 : xr];
    const int diff = d > e ? d - e : e - d;
    const auto keep =
        static_cast<unsigned>((d <= dmax) & (xr >= 0) & (e <= dmax) & (diff < delta));
    out[x] = static_cast<std::uint8_t>(invalid ^ ((invalid ^ d) & (0u - keep)));
  }
}

void validate_lr(const Image8& left_to_right, const Image8& right_to_left,
                 const ValidationParams& p, Image8& out) {
  p.validate();
  if (left_to_right.width != right_to_left.width ||
      left_to_right.height != right_to_left.height) {
    throw std::invalid_argument("validation: the two disparity maps differ in size");
  }
  out.resize(left_to_right.width, left_to_right.height);
  for (int y = 0; y < out.height; ++y) {
    validate_row(left_to_right.row(y), right_to_left.row(y), out.width, p, out.row(y));
  }
}

Image8 validate_lr(const Image8& left_to_right, const Image8& right_to_left,
                   const ValidationParams& p) {
  Image8 out;
  validate_lr(left_to_right, right_to_left, p, out);
  return out;
}

ValidationStream::ValidationStream(const ValidationParams& p, int width)
    : params_((p.validate(), p)), width_(width), line_(width, 1) {
  if (width < 1) throw std::invalid_argument("validation: line width must be at least 1");
}

const std::uint8_t* ValidationStream::push(const std::uint8_t* lr_line,
                                           const std::uint8_t* rl_line) {
  validate_row(lr_line, rl_line, width_, params_, line_.row(0));
  return line_.row(0);
}

}  // namespace stereovp::kernels
