// k x k median filter of 8-bit disparities.
//
// Output = the middle (rank (k*k-1)/2) of the k*k window values, edge pixels
// replicated (window.h; this is what cv::medianBlur does). Invalid disparities
// (D+1) are ordinary values here, as in the hardware: being the largest, they
// win only where most of the window is invalid. 3x3 uses the sorted-columns
// network (vectorisable min/max); larger windows select per pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the median filter.
struct MedianParams {
  int size = 3;  ///< window side k, odd, 1..7
  void validate() const { detail::check_window("median filter", size, 1, 7); }
};

/// Row kernel (see window.h).
class MedianRowKernel {
 public:
  MedianRowKernel(const MedianParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint8_t* out);

 private:
  void run3(const std::uint8_t* const* rows, std::uint8_t* out);
  void run_generic(const std::uint8_t* const* rows, std::uint8_t* out);

  int k_, width_;
  std::vector<std::uint8_t> padded_;  // k padded rows of width + k-1
  std::vector<std::uint8_t> lo_, mid_, hi_;  // per-column sorted triples (3x3)
};

/// Frame form.
Image8 median_filter(const Image8& in, const MedianParams& p);
/// Frame form into a reused image (resized when needed).
void median_filter(const Image8& in, const MedianParams& p, Image8& out);

/// Line-streaming form (see WindowFilterStream).
using MedianFilterStream = WindowFilterStream<MedianRowKernel, MedianParams, std::uint8_t, std::uint8_t>;

}  // namespace stereovp::kernels
