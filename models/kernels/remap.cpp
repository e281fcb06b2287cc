#include "models/kernels/remap.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

void RemapParams::validate() const {
  if (win_rows < 1 || win_rows > 4096)
    throw std::invalid_argument("remap: win_rows " + std::to_string(win_rows) + " must be in 1..4096");
  if (interpolation == Interpolation::bilinear && win_rows % 2 != 0)
    throw std::invalid_argument("remap: bilinear interpolation needs an even win_rows, not " + std::to_string(win_rows));
}

RemapStream::RemapStream(const RemapParams& p, int width, int height)
    : p_((p.validate(), p)), width_(width), height_(height),
      ring_(static_cast<std::size_t>(p.win_rows) * (width + 1), 0),
      ring_row_(static_cast<std::size_t>(p.win_rows), -1), zeros_(static_cast<std::size_t>(width + 1), 0),
      out_(static_cast<std::size_t>(width)) {
  if (width < 1 || height < 1) throw std::invalid_argument("remap: the frame must be at least 1x1");
}

void RemapStream::reset() {
  sources_ = outputs_ = 0;
  std::fill(ring_row_.begin(), ring_row_.end(), -1);
}

void RemapStream::push_source(const std::uint8_t* line) {
  if (sources_ >= height_) throw std::logic_error("remap: more source lines than the frame has");
  const int slot = sources_ % p_.win_rows;
  std::memcpy(ring_.data() + static_cast<std::size_t>(slot) * (width_ + 1), line, static_cast<std::size_t>(width_));
  ring_row_[static_cast<std::size_t>(slot)] = sources_++;
}

// Source row y if the window holds it (rows below the image are zeros), else null.
const std::uint8_t* RemapStream::row(int y) const {
  const int loading = outputs_ + p_.lag_rows();
  if (y < 0 || y > loading || y <= loading - p_.win_rows) return nullptr;
  if (y >= height_) return zeros_.data();
  const int slot = y % p_.win_rows;
  return ring_row_[static_cast<std::size_t>(slot)] == y
             ? ring_.data() + static_cast<std::size_t>(slot) * (width_ + 1)
             : nullptr;
}

const std::uint8_t* RemapStream::push_maps(const float* mapx, const float* mapy) {
  const int loading = outputs_ + p_.lag_rows();  // the source row streaming in meanwhile
  if (outputs_ >= height_) throw std::logic_error("remap: more map lines than the frame has");
  if (sources_ < std::min(height_, loading + 1)) throw std::logic_error("remap: map line before its source lines");
  const float max_x = static_cast<float>(width_ - 1), max_y = static_cast<float>(height_ - 1);
  // The loading row holds columns 0..j at output column j: a tap right of it would be stale.
  auto stale = [&](int y, int x, int j) { return y == loading && x > j; };
  for (int j = 0; j < width_; ++j) {
    const float mx = mapx[j], my = mapy[j];
    std::uint8_t v = 0;
    // Past these bounds (or NaN) no mode reads a pixel; inside them the casts are defined.
    const bool inside = mx <= max_x && my <= max_y && mx > -2.0f && my > -2.0f;
    if (!inside) {
      out_[static_cast<std::size_t>(j)] = 0;
      continue;
    }
    if (p_.interpolation == RemapParams::Interpolation::nearest) {
      const int xs = static_cast<int>(mx + 0.5f), ys = static_cast<int>(my + 0.5f);
      if (xs >= 0 && ys >= 0) {
        const std::uint8_t* r = row(ys);
        if (r && !stale(ys, xs, j)) v = r[xs];
        else ++stats_.window_misses;
      }
    } else {
      const int fxp = static_cast<int>(mx * 32.0f), fyp = static_cast<int>(my * 32.0f);
      const int x0 = fxp >= 0 ? fxp >> 5 : -1, y0 = fyp >= 0 ? fyp >> 5 : -1;
      if (x0 >= 0 && y0 >= 0) {
        const int fx = fxp & 31, fy = fyp & 31;
        const std::uint8_t *top = row(y0), *bottom = row(y0 + 1);
        const bool top_stale = stale(y0, x0, j) || (fx > 0 && stale(y0, x0 + 1, j));
        const bool bottom_stale = fy > 0 && (stale(y0 + 1, x0, j) || (fx > 0 && stale(y0 + 1, x0 + 1, j)));
        if (top && bottom && !top_stale && !bottom_stale) {
          const int sum = top[x0] * (32 - fx) * (32 - fy) + top[x0 + 1] * fx * (32 - fy) +
                          bottom[x0] * (32 - fx) * fy + bottom[x0 + 1] * fx * fy;
          v = static_cast<std::uint8_t>(sum >> 10);
        } else {
          ++stats_.window_misses;
        }
      }
    }
    out_[static_cast<std::size_t>(j)] = v;
  }
  ++outputs_;
  return out_.data();
}

Image8 remap(const Image8& src, const MapImage& mapx, const MapImage& mapy, const RemapParams& p, RemapStats* stats) {
  if (mapx.width != src.width || mapx.height != src.height || mapy.width != src.width || mapy.height != src.height)
    throw std::invalid_argument("remap: the maps must have the source's size");
  RemapStream stream(p, src.width, src.height);
  Image8 out(src.width, src.height);
  const int lag = p.lag_rows();
  for (int step = 0; step < src.height + lag; ++step) {
    if (step < src.height) stream.push_source(src.row(step));
    if (step >= lag) {
      const int y = step - lag;
      const std::uint8_t* line = stream.push_maps(mapx.row(y), mapy.row(y));
      std::copy(line, line + src.width, out.row(y));
    }
  }
  if (stats) *stats = stream.stats();
  return out;
}

}  // namespace stereovp::kernels
