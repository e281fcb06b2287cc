// XfOpenCV's remap (xf::remap) of 8-bit images through float maps, bit for bit.
//
// out(x, y) = src(mapx(x, y), mapy(x, y)). The block holds WIN_ROWS source
// rows: output row y is computed while source row y + WIN_ROWS/2 streams in,
// from the rows y + WIN_ROWS/2 - WIN_ROWS + 1 .. y + WIN_ROWS/2 (of the row
// being loaded only the columns up to the output column are in).
//   nearest:  xs = (int)(mapx + 0.5f), ys = (int)(mapy + 0.5f) (C truncation),
//             valid when xs, ys >= 0, mapx <= W-1, mapy <= H-1;
//   bilinear: X = (int)(mapx * 32), Y = (int)(mapy * 32) (truncation: 5
//             fractional bits), x0 = X >> 5, fx = X & 31 (likewise y0, fy),
//             valid when x0, y0 >= 0, mapx <= W-1, mapy <= H-1;
//             out = floor((s00 (32-fx)(32-fy) + s01 fx (32-fy) + s10 (32-fx) fy
//                          + s11 fx fy) / 1024), column W and row H reading 0.
// Invalid pixels are 0. A valid pixel whose source rows are not in the window
// (a map moving rows further than WIN_ROWS/2) is a window miss: 0 here,
// counted, where xf reads a stale or absent row. This is the interpolation of
// the Vitis Vision library; xfOpenCV 2019.1's non-URAM path swapped two of
// the four taps wrongly when x or y is odd (docs/FIDELITY.md).
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"

namespace stereovp::kernels {

using MapImage = Image<float>;

/// @brief Parameters of xf::remap.
struct RemapParams {
  enum class Interpolation { nearest, bilinear };
  Interpolation interpolation = Interpolation::bilinear;
  int win_rows = 64;  ///< WIN_ROWS: source rows held, 2..4096, even for bilinear
  int lag_rows() const { return win_rows / 2; }
  void validate() const;
};

struct RemapStats {
  std::uint64_t window_misses = 0;  ///< valid pixels whose source rows were not in the window
};

/// Frame form; the maps have the source's size.
Image8 remap(const Image8& src, const MapImage& mapx, const MapImage& mapy, const RemapParams& p,
             RemapStats* stats = nullptr);

/// @brief Line-streaming form in xf's order: push_source() the source lines
/// top to bottom; once WIN_ROWS/2 of them are in, each map line pair given to
/// push_maps() returns its output line (after the last source line the rows
/// below the image read as zeros). A frame is H source and H map lines;
/// reset() starts the next one.
class RemapStream {
 public:
  RemapStream(const RemapParams& p, int width, int height);
  void push_source(const std::uint8_t* line);
  const std::uint8_t* push_maps(const float* mapx, const float* mapy);
  void reset();
  const RemapStats& stats() const { return stats_; }

 private:
  const std::uint8_t* row(int y) const;

  RemapParams p_;
  int width_, height_;
  int sources_ = 0, outputs_ = 0;
  std::vector<std::uint8_t> ring_;  // win_rows rows of width + 1 (column W reads 0)
  std::vector<int> ring_row_;       // which source row each slot holds
  std::vector<std::uint8_t> zeros_, out_;
  RemapStats stats_;
};

}  // namespace stereovp::kernels
