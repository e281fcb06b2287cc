// k x k arithmetic mean prefilter of 8-bit images.
//
// Output = round-to-nearest(sum / (k*k)), sum over the k x k window with the
// edge pixels replicated (window.h). k*k is odd, so there are no ties. The
// hardware computes it without a divider as ((sum + (k*k-1)/2) * M) >> S with
// M = ceil(2^S / (k*k)) and 2^S >= (255*k*k + k*k) * k*k; the tests check it
// equals the division for every reachable sum and every supported k.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the mean filter.
struct MeanParams {
  int size = 3;  ///< window side k, odd, 1..15 (15x15 sums still fit 16 bits)
  void validate() const { detail::check_window("mean filter", size, 1, 15); }
};

/// The multiply-shift that replaces division by k*k (exposed for the tests and RTL).
struct MeanDivider {
  std::uint32_t multiplier;  ///< M = ceil(2^shift / (k*k))
  unsigned shift;            ///< S
  std::uint32_t rounding;    ///< (k*k-1)/2, added before the multiply
  std::uint32_t apply(std::uint32_t sum) const { return ((sum + rounding) * multiplier) >> shift; }
};
MeanDivider mean_divider(int size);

/// Row kernel (see window.h); owns its scratch so no per-pixel allocation.
class MeanRowKernel {
 public:
  MeanRowKernel(const MeanParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint8_t* out);

 private:
  int k_, width_;
  MeanDivider div_;
  std::vector<std::uint16_t> colsum_;  // width + k-1, edges replicated
  std::vector<std::uint16_t> hsum_;    // window sums of one row
};

/// Frame form.
Image8 mean_filter(const Image8& in, const MeanParams& p);
/// Frame form into a reused image (resized when needed).
void mean_filter(const Image8& in, const MeanParams& p, Image8& out);

/// Line-streaming form (see WindowFilterStream).
using MeanFilterStream = WindowFilterStream<MeanRowKernel, MeanParams, std::uint8_t, std::uint8_t>;

}  // namespace stereovp::kernels
