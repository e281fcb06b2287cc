#include "models/kernels/adsw_refine.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

void check_range(const char* what, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string("ADSW refinement: ") + what + " " + std::to_string(v) + " must be in " +
                                std::to_string(lo) + ".." + std::to_string(hi));
}

constexpr std::uint16_t kValid = 0x100;

}  // namespace

void AdswRefineParams::validate() const {
  detail::check_window("ADSW refinement", size, 3, 63);
  check_range("max_disparity", max_disparity, 1, 254);
  check_range("delta", delta, 1, 255);
  check_range("seg_tolerance", seg_tolerance, 0, 15);
  check_range("min_votes", min_votes, 1, size * size);
}

void adsw_consistency_row(const std::uint16_t* left, const std::uint16_t* right, int width, const AdswRefineParams& p,
                          std::uint16_t* out) {
  for (int x = 0; x < width; ++x) {
    const int d = left[x] & 0xFF, xr = x - d;
    bool valid = d <= p.max_disparity && xr >= 0;
    if (valid) {
      const int dr = right[xr] & 0xFF, seg_l = (left[x] >> 8) & 0xF, seg_r = (right[xr] >> 8) & 0xF;
      valid = std::abs(d - dr) < p.delta && std::abs(seg_l - seg_r) <= p.seg_tolerance;
    }
    out[x] = static_cast<std::uint16_t>(valid ? d | kValid : 0);
  }
}

void inpaint_background_row(const std::int16_t* voted, int width, std::int16_t* nearest_left, std::uint8_t* out) {
  // Nearest valid to the left (a forward pass), then to the right.
  int left = -1;
  for (int x = 0; x < width; ++x) {
    if (voted[x] >= 0) left = voted[x];
    nearest_left[x] = static_cast<std::int16_t>(left);
  }
  int right = -1;
  for (int x = width - 1; x >= 0; --x) {
    if (voted[x] >= 0) right = voted[x];
    const int l = nearest_left[x];
    const int v = l < 0 ? right : (right < 0 ? l : std::min(l, right));
    out[x] = static_cast<std::uint8_t>(v < 0 ? 0 : v);
  }
}

AdswVoteRowKernel::AdswVoteRowKernel(const AdswRefineParams& p, int width)
    : p_((p.validate(), detail::check_width("ADSW refinement", width), p)), width_(width),
      count_sum_(std::size_t(width) + 1), voted_(std::size_t(width)), nearest_left_(std::size_t(width)) {
  for (auto& v : vote_) v.resize(std::size_t(width) + 1);
}

void AdswVoteRowKernel::operator()(const std::uint16_t* const* rows, std::uint8_t* out) {
  // Vertical: per column the valid count and the per-bit majority.
  for (auto& v : vote_) v[0] = 0;
  count_sum_[0] = 0;
  for (int x = 0; x < width_; ++x) {
    std::uint32_t n = 0, ones[8] = {};
    for (int i = 0; i < p_.size; ++i) {
      const std::uint16_t w = rows[i][x];
      if (!(w & kValid)) continue;
      ++n;
      for (int b = 0; b < 8; ++b) ones[b] += (w >> b) & 1u;
    }
    count_sum_[x + 1] = count_sum_[x] + n;
    for (int b = 0; b < 8; ++b) vote_[b][x + 1] = vote_[b][x] + (2 * ones[b] > n ? n : 0);
  }
  // Horizontal: the columns' votes weighted by their counts, per bit.
  const int r = p_.size / 2;
  for (int x = 0; x < width_; ++x) {
    const int lo = std::max(0, x - r), hi = std::min(width_, x + r + 1);
    const std::uint32_t total = count_sum_[hi] - count_sum_[lo];
    int d = -1;
    if (total >= std::uint32_t(p_.min_votes)) {
      d = 0;
      for (int b = 0; b < 8; ++b) d |= int(2 * (vote_[b][hi] - vote_[b][lo]) > total) << b;
    }
    voted_[x] = static_cast<std::int16_t>(d);
  }
  inpaint_background_row(voted_.data(), width_, nearest_left_.data(), out);
}

Image8 adsw_refine(const DisparityWordImage& left, const DisparityWordImage& right, const AdswRefineParams& p) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("ADSW refinement: the disparity maps differ in size");
  AdswVoteRowKernel kernel(p, left.width);
  Image<std::uint16_t> labelled(left.width, left.height);
  for (int y = 0; y < left.height; ++y) adsw_consistency_row(left.row(y), right.row(y), left.width, p, labelled.row(y));
  Image8 out;
  detail::run_window_frame(labelled, p.size, kernel, out, detail::VerticalBorder::zero);
  return out;
}

AdswRefineStream::AdswRefineStream(const AdswRefineParams& p, int width)
    : p_(p), width_(width), labelled_(std::size_t(std::max(width, 0))), kernel_(p, width),
      stream_(p.size, width, detail::VerticalBorder::zero) {}

const std::uint8_t* AdswRefineStream::push(const std::uint16_t* left, const std::uint16_t* right) {
  adsw_consistency_row(left, right, width_, p_, labelled_.data());
  return stream_.push(labelled_.data(), kernel_);
}

}  // namespace stereovp::kernels
