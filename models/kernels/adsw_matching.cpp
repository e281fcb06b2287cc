#include "models/kernels/adsw_matching.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

void check_range(const char* what, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string("ADSW matching: ") + what + " " + std::to_string(v) + " must be in " +
                                std::to_string(lo) + ".." + std::to_string(hi));
}

inline unsigned popcount6(unsigned v) {
  v = (v & 0x15u) + ((v >> 1) & 0x15u);
  return (v & 3u) + ((v >> 2) & 3u) + ((v >> 4) & 3u);
}

}  // namespace

int AdswMatchingParams::radius(int code) const { return std::max(1, (size / 2) >> std::min(code, 2)); }

void AdswMatchingParams::validate() const {
  detail::check_window("ADSW matching", size, 3, 31);
  check_range("max_disparity", max_disparity, 0, 254);
  check_range("weight_limit", weight_limit, 1, 6);
  check_range("spatial_shift", spatial_shift, 0, 4);
}

AdswMatchingRowKernel::AdswMatchingRowKernel(const AdswMatchingParams& p, int width)
    : p_((p.validate(), detail::check_width("ADSW matching", width), p)), width_(width),
      pad_(p.size / 2 + p.max_disparity), stride_(width + 2 * pad_), num_(std::size_t(width)),
      den_(std::size_t(width)), best_cost_(std::size_t(width)), best_lr_(std::size_t(width)),
      best_rl_(std::size_t(width)) {
  for (Plane* plane : {&left_, &right_}) {
    plane->seg.resize(std::size_t(p.size) * stride_);
    plane->census.resize(std::size_t(p.size) * stride_);
    plane->radius.resize(std::size_t(width));
  }
}

void AdswMatchingRowKernel::unpack(const std::uint32_t* const* rows) {
  const int centre = p_.size / 2;
  for (int i = 0; i < p_.size; ++i) {
    for (int side = 0; side < 2; ++side) {
      Plane& plane = side == 0 ? left_ : right_;
      std::uint8_t* seg = plane.seg.data() + std::size_t(i) * stride_;
      std::uint8_t* census = plane.census.data() + std::size_t(i) * stride_;
      for (int j = 0; j < stride_; ++j) {
        const auto r = static_cast<std::uint16_t>(rows[i][detail::clamp_index(j - pad_, width_)] >> (16 * side));
        seg[j] = static_cast<std::uint8_t>(adsw::segment(r));
        census[j] = static_cast<std::uint8_t>(adsw::census(r));
        if (i == centre && j >= pad_ && j < pad_ + width_)
          plane.radius[j - pad_] = static_cast<std::uint8_t>(p_.radius(adsw::window_code(r)));
      }
    }
  }
}

void AdswMatchingRowKernel::match(const Plane& ref, const Plane& other, int sign, std::uint8_t* best) {
  const int r_max = p_.size / 2, two_k = 2 * p_.weight_limit;
  std::fill(best_cost_.begin(), best_cost_.end(), std::uint16_t(0xFFFF));
  std::fill(best, best + width_, std::uint8_t(0));
  const std::uint8_t* radius = ref.radius.data();
  for (int d = 0; d <= p_.max_disparity; ++d) {
    std::fill(num_.begin(), num_.end(), 0u);
    std::fill(den_.begin(), den_.end(), 0u);
    const int shift = sign * d;
    const std::uint8_t* ref_centre = ref.seg.data() + std::size_t(r_max) * stride_ + pad_;
    const std::uint8_t* other_centre = other.seg.data() + std::size_t(r_max) * stride_ + pad_ + shift;
    for (int i = 0; i < p_.size; ++i) {
      const int dy = std::abs(i - r_max);
      const std::size_t row = std::size_t(i) * stride_ + pad_;
      for (int dx = -r_max; dx <= r_max; ++dx) {
        const int cheb = std::max(std::abs(dx), dy);
        const int m = (std::abs(dx) + dy) >> p_.spatial_shift;
        const std::uint8_t* rs = ref.seg.data() + row + dx;
        const std::uint8_t* rc = ref.census.data() + row + dx;
        const std::uint8_t* os = other.seg.data() + row + dx + shift;
        const std::uint8_t* oc = other.census.data() + row + dx + shift;
        for (int x = 0; x < width_; ++x) {
          const int k_ref = std::min(p_.weight_limit, std::abs(rs[x] - ref_centre[x]) + m);
          const int k_other = std::min(p_.weight_limit, std::abs(os[x] - other_centre[x]) + m);
          const std::uint32_t w = radius[x] >= cheb ? 1u << (two_k - k_ref - k_other) : 0u;
          num_[x] += w * popcount6(unsigned(rc[x] ^ oc[x]));
          den_[x] += w;
        }
      }
    }
    // Candidates outside the other image are skipped, so d = 0 always competes.
    const int lo = sign < 0 ? d : 0, hi = sign < 0 ? width_ : width_ - d;
    for (int x = lo; x < hi; ++x) {
      const auto cost = static_cast<std::uint16_t>((num_[x] << 8) / den_[x]);
      if (cost < best_cost_[x]) {
        best_cost_[x] = cost;
        best[x] = static_cast<std::uint8_t>(d);
      }
    }
  }
}

void AdswMatchingRowKernel::operator()(const std::uint32_t* const* rows, std::uint32_t* out) {
  unpack(rows);
  match(left_, right_, -1, best_lr_.data());
  match(right_, left_, +1, best_rl_.data());
  const std::size_t centre = std::size_t(p_.size / 2) * stride_ + pad_;
  for (int x = 0; x < width_; ++x) {
    const std::uint32_t lr = best_lr_[x] | std::uint32_t(left_.seg[centre + x]) << 8;
    const std::uint32_t rl = best_rl_[x] | std::uint32_t(right_.seg[centre + x]) << 8;
    out[x] = lr | rl << 16;
  }
}

AdswDisparities adsw_match(const RecordImage& left, const RecordImage& right, const AdswMatchingParams& p) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("ADSW matching: the record images differ in size");
  Image<std::uint32_t> packed(left.width, left.height);
  for (std::size_t i = 0; i < packed.pixels.size(); ++i)
    packed.pixels[i] = left.pixels[i] | std::uint32_t(right.pixels[i]) << 16;
  AdswMatchingRowKernel kernel(p, left.width);
  Image<std::uint32_t> both;
  detail::run_window_frame(packed, p.size, kernel, both);
  AdswDisparities out{DisparityWordImage(left.width, left.height), DisparityWordImage(left.width, left.height)};
  for (std::size_t i = 0; i < both.pixels.size(); ++i) {
    out.left.pixels[i] = static_cast<std::uint16_t>(both.pixels[i]);
    out.right.pixels[i] = static_cast<std::uint16_t>(both.pixels[i] >> 16);
  }
  return out;
}

}  // namespace stereovp::kernels
