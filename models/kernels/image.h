// Plain owning image used by every kernel: contiguous rows, stride == width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace stereovp::kernels {

/// @brief A width x height image of T, rows stored contiguously top to bottom.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> pixels;

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), pixels(checked_count(w, h), fill) {}

  T* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width; }
  const T* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width; }
  T& at(int x, int y) { return row(y)[x]; }
  const T& at(int x, int y) const { return row(y)[x]; }
  bool empty() const { return pixels.empty(); }
  /// Makes the image w x h, keeping the allocation (and stale pixels) when the
  /// size already matches: frame functions writing into it reuse buffers.
  void resize(int w, int h) {
    if (w == width && h == height) return;
    pixels.assign(checked_count(w, h), T{});
    width = w;
    height = h;
  }
  bool operator==(const Image& o) const {
    return width == o.width && height == o.height && pixels == o.pixels;
  }
  bool operator!=(const Image& o) const { return !(*this == o); }

 private:
  static std::size_t checked_count(int w, int h) {
    if (w < 0 || h < 0) throw std::invalid_argument("image size must not be negative");
    return static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  }
};

using Image8 = Image<std::uint8_t>;
/// Census codes: one 64-bit word per pixel, low n*n-1 bits used.
using CensusImage = Image<std::uint64_t>;

}  // namespace stereovp::kernels
