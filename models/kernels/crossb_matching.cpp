#include "models/kernels/crossb_matching.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "models/kernels/cross_arms.h"

namespace stereovp::kernels {

namespace {

void check_range(const char* what, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string("cross-based matching: ") + what + " " + std::to_string(v) +
                                " must be in " + std::to_string(lo) + ".." + std::to_string(hi));
}

inline std::uint8_t popcount6(std::uint8_t v) {
  v = static_cast<std::uint8_t>((v & 0x15) + ((v >> 1) & 0x15));
  return static_cast<std::uint8_t>((v & 3) + ((v >> 2) & 3) + ((v >> 4) & 3));
}

}  // namespace

CrossbMatchingParams CrossbMatchingParams::with_arm(int max_arm) {
  CrossbMatchingParams p;
  p.max_arm = max_arm;
  p.size = 2 * max_arm + 1;
  return p;
}

void CrossbMatchingParams::validate() const {
  check_range("max_arm", max_arm, 1, 31);
  if (size != 2 * max_arm + 1)
    throw std::invalid_argument("cross-based matching: the window is " + std::to_string(2 * max_arm + 1) +
                                " rows for max_arm " + std::to_string(max_arm) + ", not " + std::to_string(size));
  check_range("tau", tau, 1, 255);
  check_range("max_disparity", max_disparity, 0, 254);
  check_range("tophat_weight", tophat_weight, 0, 3);
}

CrossbMatchingRowKernel::CrossbMatchingRowKernel(const CrossbMatchingParams& p, int width)
    : p_((p.validate(), detail::check_width("cross-based matching", width), p)), width_(width),
      pad_(p.max_arm + p.max_disparity), stride_(width + 2 * pad_), span_(width + 2 * p.max_arm),
      rows_(std::size_t(p.size)), arm_left_(std::size_t(width)), arm_right_(std::size_t(width)),
      arm_up_(std::size_t(span_)), arm_down_(std::size_t(span_)), masks_(std::size_t(p.size) * span_),
      sums_(std::size_t(span_)), integral_(std::size_t(span_) + 1), best_cost_(std::size_t(width)),
      best_lr_(std::size_t(width)), best_rl_(std::size_t(width)) {
  for (Plane* plane : {&left_, &right_}) {
    plane->y.resize(std::size_t(p.size) * stride_);
    plane->census.resize(std::size_t(p.size) * stride_);
    plane->tophat.resize(std::size_t(p.size) * stride_);
  }
}

void CrossbMatchingRowKernel::unpack(const std::uint64_t* const* rows) {
  for (int i = 0; i < p_.size; ++i) {
    for (int side = 0; side < 2; ++side) {
      Plane& plane = side == 0 ? left_ : right_;
      const std::size_t base = std::size_t(i) * stride_;
      for (int j = 0; j < stride_; ++j) {
        const auto r = static_cast<std::uint32_t>(rows[i][detail::clamp_index(j - pad_, width_)] >> (32 * side));
        plane.y[base + j] = static_cast<std::uint8_t>(crossb::luminance(r));
        plane.census[base + j] = static_cast<std::uint8_t>(crossb::census(r));
        plane.tophat[base + j] = static_cast<std::uint8_t>(crossb::tophat_census(r));
      }
    }
  }
}

void CrossbMatchingRowKernel::match(const Plane& ref, const Plane& other, int sign, std::uint8_t* best) {
  const int L = p_.max_arm, first = pad_ - L;  // plane column of region column 0 (image column -L)
  cross::horizontal_arms(ref.y.data() + std::size_t(L) * stride_ + pad_, 0, width_, L, p_.tau, arm_left_.data(),
                         arm_right_.data());
  for (int i = 0; i < p_.size; ++i) rows_[i] = ref.y.data() + std::size_t(i) * stride_ + first;
  cross::vertical_arms(rows_.data(), span_, L, p_.tau, arm_up_.data(), arm_down_.data());
  cross::vertical_masks(arm_up_.data(), arm_down_.data(), span_, L, masks_.data());
  std::fill(best_cost_.begin(), best_cost_.end(), 0xFFFFFFFFu);
  std::fill(best, best + width_, std::uint8_t(0));
  const auto weight = static_cast<std::uint8_t>(p_.tophat_weight);
  std::uint16_t* __restrict sums = sums_.data();
  for (int d = 0; d <= p_.max_disparity; ++d) {
    std::fill(sums_.begin(), sums_.end(), std::uint16_t(0));
    const int shift = sign * d;
    for (int i = 0; i < p_.size; ++i) {
      const std::size_t row = std::size_t(i) * stride_ + first;
      const std::uint8_t* __restrict rc = ref.census.data() + row;
      const std::uint8_t* __restrict rt = ref.tophat.data() + row;
      const std::uint8_t* __restrict oc = other.census.data() + row + shift;
      const std::uint8_t* __restrict ot = other.tophat.data() + row + shift;
      const std::uint8_t* __restrict mask = masks_.data() + std::size_t(i) * span_;
      // 8-bit lanes: a term is at most 6 + 3 x 6 = 24, a column sum at most 24 x 63.
      for (int j = 0; j < span_; ++j) {
        const auto term = static_cast<std::uint8_t>(popcount6(rc[j] ^ oc[j]) + weight * popcount6(rt[j] ^ ot[j]));
        sums[j] = static_cast<std::uint16_t>(sums[j] + (term & mask[j]));
      }
    }
    integral_[0] = 0;
    for (int j = 0; j < span_; ++j) integral_[j + 1] = integral_[j] + sums_[j];
    // Candidates outside the other image are skipped, so d = 0 always competes.
    const int lo = sign < 0 ? d : 0, hi = sign < 0 ? width_ : width_ - d;
    for (int x = lo; x < hi; ++x) {
      const std::uint32_t cost = integral_[x + L + arm_right_[x] + 1] - integral_[x + L - arm_left_[x]];
      if (cost < best_cost_[x]) {
        best_cost_[x] = cost;
        best[x] = static_cast<std::uint8_t>(d);
      }
    }
  }
}

void CrossbMatchingRowKernel::operator()(const std::uint64_t* const* rows, std::uint32_t* out) {
  unpack(rows);
  match(left_, right_, -1, best_lr_.data());
  match(right_, left_, +1, best_rl_.data());
  const std::size_t centre = std::size_t(p_.max_arm) * stride_ + pad_;
  for (int x = 0; x < width_; ++x) {
    const std::uint32_t lr = best_lr_[x] | std::uint32_t(left_.y[centre + x]) << 8;
    const std::uint32_t rl = best_rl_[x] | std::uint32_t(right_.y[centre + x]) << 8;
    out[x] = lr | rl << 16;
  }
}

CrossDisparities crossb_match(const CrossRecordImage& left, const CrossRecordImage& right,
                              const CrossbMatchingParams& p) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("cross-based matching: the record images differ in size");
  Image<std::uint64_t> packed(left.width, left.height);
  for (std::size_t i = 0; i < packed.pixels.size(); ++i)
    packed.pixels[i] = left.pixels[i] | std::uint64_t(right.pixels[i]) << 32;
  CrossbMatchingRowKernel kernel(p, left.width);
  Image<std::uint32_t> both;
  detail::run_window_frame(packed, p.size, kernel, both);
  CrossDisparities out{CrossDisparityImage(left.width, left.height), CrossDisparityImage(left.width, left.height)};
  for (std::size_t i = 0; i < both.pixels.size(); ++i) {
    out.left.pixels[i] = static_cast<std::uint16_t>(both.pixels[i]);
    out.right.pixels[i] = static_cast<std::uint16_t>(both.pixels[i] >> 16);
  }
  return out;
}

}  // namespace stereovp::kernels
