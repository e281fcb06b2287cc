// n x n census transform of 8-bit images into 64-bit codes.
//
// Code layout: the n*n-1 neighbours in raster order (top row first, left to
// right), skipping the centre; the first neighbour (top-left) is the most
// significant used bit (bit n*n-2), the last (bottom-right) is bit 0; bits
// above n*n-2 are zero. Bit = 1 when neighbour < centre (strict). Neighbours
// outside the image are the replicated edge pixels (window.h), or zeros with
// Border::zero (XfOpenCV's census, XF_BORDER_CONSTANT).
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the census transform.
struct CensusParams {
  enum class Border { replicate, zero };
  int size = 7;                       ///< window side n, odd, 3..7 (7x7 = 48 bits)
  Border border = Border::replicate;  ///< neighbours outside the image
  int bits() const { return size * size - 1; }
  void validate() const { detail::check_window("census", size, 3, 7); }
  detail::VerticalBorder vertical_border() const {
    return border == Border::zero ? detail::VerticalBorder::zero : detail::VerticalBorder::replicate;
  }
};

/// Row kernel (see window.h).
class CensusRowKernel {
 public:
  CensusRowKernel(const CensusParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint64_t* out);

 private:
  int n_, width_;
  bool zero_border_;
  std::vector<std::uint8_t> padded_;  // n padded input rows of width + n-1
  std::vector<std::uint8_t> acc_;     // 8 comparison bits per pixel being collected
};

/// Frame form.
CensusImage census_transform(const Image8& in, const CensusParams& p);
/// Frame form into a reused image (resized when needed).
void census_transform(const Image8& in, const CensusParams& p, CensusImage& out);

/// Line-streaming form (see WindowFilterStream); construct it with
/// p.vertical_border() for Border::zero.
using CensusStream = WindowFilterStream<CensusRowKernel, CensusParams, std::uint8_t, std::uint64_t>;

}  // namespace stereovp::kernels
