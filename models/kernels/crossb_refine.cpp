#include "models/kernels/crossb_refine.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "models/kernels/adsw_refine.h"
#include "models/kernels/cross_arms.h"

namespace stereovp::kernels {

namespace {

void check_range(const char* what, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string("cross-based refinement: ") + what + " " + std::to_string(v) +
                                " must be in " + std::to_string(lo) + ".." + std::to_string(hi));
}

constexpr std::uint32_t kReliable = 0x100;
constexpr std::uint8_t kUnreliable = 0xFF;  // above every disparity (D <= 254)

}  // namespace

CrossbRefineParams CrossbRefineParams::with_arm(int max_arm) {
  CrossbRefineParams p;
  p.max_arm = max_arm;
  p.size = 2 * max_arm + 1;
  return p;
}

void CrossbRefineParams::validate() const {
  check_range("max_arm", max_arm, 1, 31);
  if (size != 2 * max_arm + 1)
    throw std::invalid_argument("cross-based refinement: the window is " + std::to_string(2 * max_arm + 1) +
                                " rows for max_arm " + std::to_string(max_arm) + ", not " + std::to_string(size));
  check_range("tau", tau, 1, 255);
  check_range("max_disparity", max_disparity, 1, 254);
  check_range("delta", delta, 1, 255);
}

void crossb_reliability_row(const std::uint16_t* left, const std::uint16_t* right, int width,
                            const CrossbRefineParams& p, std::uint32_t* out) {
  for (int x = 0; x < width; ++x) {
    const int d = left[x] & 0xFF, xr = x - d;
    const bool reliable = d <= p.max_disparity && xr >= 0 && std::abs(d - (right[xr] & 0xFF)) < p.delta;
    out[x] = std::uint32_t(d) | (reliable ? kReliable : 0u) | std::uint32_t(left[x] >> 8) << 9;
  }
}

CrossbVoteRowKernel::CrossbVoteRowKernel(const CrossbRefineParams& p, int width)
    : p_((p.validate(), detail::check_width("cross-based refinement", width), p)), width_(width),
      span_(width + 2 * p.max_arm), y_(std::size_t(p.size) * span_), disp_(std::size_t(p.size) * span_),
      rows_(std::size_t(p.size)), arm_left_(std::size_t(width)), arm_right_(std::size_t(width)),
      arm_up_(std::size_t(span_)), arm_down_(std::size_t(span_)), masks_(std::size_t(p.size) * span_),
      sums_(std::size_t(span_)), integral_(std::size_t(span_) + 1), best_votes_(std::size_t(width)),
      voted_(std::size_t(width)), nearest_left_(std::size_t(width)) {}

void CrossbVoteRowKernel::operator()(const std::uint32_t* const* rows, std::uint8_t* out) {
  const int L = p_.max_arm;
  for (int i = 0; i < p_.size; ++i) {
    for (int j = 0; j < span_; ++j) {
      const std::uint32_t w = rows[i][detail::clamp_index(j - L, width_)];
      y_[std::size_t(i) * span_ + j] = static_cast<std::uint8_t>(w >> 9);
      disp_[std::size_t(i) * span_ + j] = w & kReliable ? static_cast<std::uint8_t>(w) : kUnreliable;
    }
    rows_[i] = y_.data() + std::size_t(i) * span_;
  }
  cross::horizontal_arms(rows_[L] + L, 0, width_, L, p_.tau, arm_left_.data(), arm_right_.data());
  cross::vertical_arms(rows_.data(), span_, L, p_.tau, arm_up_.data(), arm_down_.data());
  cross::vertical_masks(arm_up_.data(), arm_down_.data(), span_, L, masks_.data());
  std::fill(best_votes_.begin(), best_votes_.end(), 0u);
  std::fill(voted_.begin(), voted_.end(), std::int16_t(-1));
  std::uint16_t* __restrict sums = sums_.data();
  for (int d = 0; d <= p_.max_disparity; ++d) {
    std::fill(sums_.begin(), sums_.end(), std::uint16_t(0));
    const auto target = static_cast<std::uint8_t>(d);
    for (int i = 0; i < p_.size; ++i) {
      const std::uint8_t* __restrict disp = disp_.data() + std::size_t(i) * span_;
      const std::uint8_t* __restrict mask = masks_.data() + std::size_t(i) * span_;
      for (int j = 0; j < span_; ++j) sums[j] = static_cast<std::uint16_t>(sums[j] + ((disp[j] == target) & mask[j] & 1));
    }
    integral_[0] = 0;
    for (int j = 0; j < span_; ++j) integral_[j + 1] = integral_[j] + sums_[j];
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t votes = integral_[x + L + arm_right_[x] + 1] - integral_[x + L - arm_left_[x]];
      if (votes > best_votes_[x]) {
        best_votes_[x] = votes;
        voted_[x] = static_cast<std::int16_t>(d);
      }
    }
  }
  inpaint_background_row(voted_.data(), width_, nearest_left_.data(), out);
}

Image8 crossb_refine(const CrossDisparityImage& left, const CrossDisparityImage& right, const CrossbRefineParams& p) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("cross-based refinement: the disparity maps differ in size");
  CrossbVoteRowKernel kernel(p, left.width);
  Image<std::uint32_t> labelled(left.width, left.height);
  for (int y = 0; y < left.height; ++y)
    crossb_reliability_row(left.row(y), right.row(y), left.width, p, labelled.row(y));
  Image8 out;
  detail::run_window_frame(labelled, p.size, kernel, out);
  return out;
}

CrossbRefineStream::CrossbRefineStream(const CrossbRefineParams& p, int width)
    : p_(p), width_(width), labelled_(std::size_t(std::max(width, 0))), kernel_(p, width), stream_(p.size, width) {}

const std::uint8_t* CrossbRefineStream::push(const std::uint16_t* left, const std::uint16_t* right) {
  crossb_reliability_row(left, right, width_, p_, labelled_.data());
  return stream_.push(labelled_.data(), kernel_);
}

}  // namespace stereovp::kernels
