#include "models/kernels/adsw_preprocess.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

void AdswPreprocessParams::validate() const {
  if (size != 7) throw std::invalid_argument("ADSW pre-processing: the window is 7x7, not " + std::to_string(size));
  if (mad_low < 0 || mad_low > mad_high || mad_high > 255)
    throw std::invalid_argument("ADSW pre-processing: thresholds mad_low " + std::to_string(mad_low) +
                                " and mad_high " + std::to_string(mad_high) + " must satisfy 0 <= low <= high <= 255");
}

AdswPreprocessRowKernel::AdswPreprocessRowKernel(const AdswPreprocessParams& p, int width)
    : width_((p.validate(), detail::check_width("ADSW pre-processing", width), width)),
      low_sum_(48 * p.mad_low), high_sum_(48 * p.mad_high),
      padded_(static_cast<std::size_t>(7) * (width + 6)), sad_(static_cast<std::size_t>(width)) {}

void AdswPreprocessRowKernel::operator()(const std::uint8_t* const* rows, std::uint16_t* out) {
  const int stride = width_ + 6;
  for (int i = 0; i < 7; ++i) detail::pad_row(rows[i], width_, 3, padded_.data() + i * stride);
  const std::uint8_t* centre = padded_.data() + 3 * stride + 3;
  std::fill(sad_.begin(), sad_.end(), 0);
  // Offset by offset over the whole row, so the loop over x vectorises.
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -3; dx <= 3; ++dx) {
      const std::uint8_t* q = centre + dy * stride + dx;
      for (int x = 0; x < width_; ++x) sad_[x] = static_cast<std::uint16_t>(sad_[x] + std::abs(q[x] - centre[x]));
    }
  }
  for (int x = 0; x < width_; ++x) {
    const int c = centre[x];
    int bits = 0;
    for (int i = 0; i < 6; ++i) {
      const int v = centre[x + adsw::kCensusOffsets[i][1] * stride + adsw::kCensusOffsets[i][0]];
      bits |= (v < c) << i;
    }
    const int seg = (centre[x - stride] + 2 * c + centre[x + stride]) >> 6;
    const int code = sad_[x] < low_sum_ ? 0 : (sad_[x] < high_sum_ ? 1 : 2);
    out[x] = adsw::record(seg, bits, code);
  }
}

RecordImage adsw_preprocess(const Image8& in, const AdswPreprocessParams& p) {
  AdswPreprocessRowKernel kernel(p, in.width);
  RecordImage out;
  detail::run_window_frame(in, p.size, kernel, out);
  return out;
}

}  // namespace stereovp::kernels
