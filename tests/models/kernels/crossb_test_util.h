// Shared naive references of the cross-based kernel tests, written from the
// definitions (Zhang, Lu, Lafruit's arms; the vertical-first region of seed
// 003): pixel by pixel, coordinates clamped, no integral images.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <functional>

#include "models/kernels/image.h"

namespace stereovp::kernels::test {

/// Luminance with clamped coordinates.
struct Luma {
  std::function<int(int, int)> at;  // (x, y) inside the image
  int width, height;
  int operator()(int x, int y) const { return at(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1)); }
};

/// The arm of (x, y) in direction (sx, sy): the largest k <= L with every
/// pixel 1..k away within tau, at least 1.
inline int naive_arm(const Luma& y, int px, int py, int sx, int sy, int L, int tau) {
  int k = 0;
  while (k < L && std::abs(y(px + sx * (k + 1), py + sy * (k + 1)) - y(px, py)) < tau) ++k;
  return std::max(k, 1);
}

/// Sum of f(x', y') over the vertical-first region of p = (x, y): columns
/// x - left .. x + right, each over its own pixel's up and down arms.
inline long naive_region_sum(const Luma& y, int x, int py, int L, int tau, const std::function<long(int, int)>& f) {
  long sum = 0;
  const int left = naive_arm(y, x, py, -1, 0, L, tau), right = naive_arm(y, x, py, 1, 0, L, tau);
  for (int cx = x - left; cx <= x + right; ++cx) {
    const int up = naive_arm(y, cx, py, 0, -1, L, tau), down = naive_arm(y, cx, py, 0, 1, L, tau);
    for (int cy = py - up; cy <= py + down; ++cy) sum += f(cx, cy);
  }
  return sum;
}

}  // namespace stereovp::kernels::test
