// The x-Sobel prefilter of OpenCV's StereoBM (PREFILTER_XSOBEL), bit for bit.
//
// out(x, y) = clip(d(x, y), -cap, cap) + cap, with d the 3x3 horizontal Sobel
// derivative  (p[y-1][x+1] - p[y-1][x-1]) + 2 (p[y][x+1] - p[y][x-1])
// + (p[y+1][x+1] - p[y+1][x-1]) and rows reflected at the top and bottom
// without repeating the edge (row -1 is row 1, BORDER_REFLECT_101). Output
// values are 0..2*cap; `cap` is StereoBM's preFilterCap (1..63).
// OpenCV's own edge rules, kept so the output equals it: the first and last
// column are `cap` (no derivative there), and it filters rows in pairs, so
// when the height is odd the last row is `cap` too. XfOpenCV's StereoBM
// prefilter (Rows::xf) differs only in the first and last row, which it sets
// to `cap` (xf::Sobel with a constant border, whose border pixels its clip
// stage zeroes).
#pragma once

#include <cstdint>

#include "models/kernels/image.h"
#include "models/kernels/window.h"

namespace stereovp::kernels {

/// @brief Parameters of the x-Sobel prefilter.
struct XSobelParams {
  enum class Rows { opencv, xf };  ///< whose rule the first and last rows follow
  int size = 3;             ///< the Sobel window (fixed)
  int pre_filter_cap = 31;  ///< StereoBM preFilterCap, 1..63
  Rows rows = Rows::opencv;
  void validate() const;
};

/// Row kernel (see window.h).
class XSobelRowKernel {
 public:
  XSobelRowKernel(const XSobelParams& p, int width);
  void operator()(const std::uint8_t* const* rows, std::uint8_t* out) const;

 private:
  int cap_, width_;
};

/// Frame form.
Image8 xsobel_prefilter(const Image8& in, const XSobelParams& p);

/// @brief Line-streaming form: push() the input lines top to bottom (each
/// returns the output line it completes, nullptr while the two line buffers
/// fill), then flush() until nullptr.
class XSobelStream {
 public:
  XSobelStream(const XSobelParams& p, int width);
  const std::uint8_t* push(const std::uint8_t* line);
  const std::uint8_t* flush();
  void reset() { stream_.reset(); }

 private:
  using Rows = WindowFilterStream<XSobelRowKernel, XSobelParams, std::uint8_t, std::uint8_t,
                                  detail::VerticalBorder::reflect101>;
  const std::uint8_t* edge_rows(const std::uint8_t* line, bool last) const;

  Rows stream_;
  XSobelParams::Rows rule_;
  std::vector<std::uint8_t> edge_row_;  // all `cap`: rows without a derivative
};

}  // namespace stereovp::kernels
