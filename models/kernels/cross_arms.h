// Cross-based support regions (Zhang, Lu, Lafruit, seed 003's [8]) shared by
// the cross-based matcher and its refinement: the four arms of a pixel p and
// the vertical-first sum over the region they span.
//
// Arm rule: the arm in one direction is the largest k <= max_arm such that
// every pixel q at distance 1..k along it has |I(q) - I(p)| < tau, and at
// least 1, so the region always holds the 3x3 cross the seed requires.
// Coordinates outside the image are clamped (replicated edges, as in every
// window block): a replicated pixel continues the arm of an edge pixel.
//
// Vertical-first region (Wang/Yi, seed 003's [9]): U(p) = the union over the
// pixels q of p's horizontal segment of q's vertical segment. A sum over U(p)
// is a vertical sum per column over that column pixel's own vertical arms,
// then a row integral over p's horizontal arms.
#pragma once

#include <cstdint>
#include <cstdlib>

namespace stereovp::kernels::cross {

/// Left and right arms of pixels [begin, end) of a row; row[begin - max_arm ..
/// end + max_arm) must be readable (the caller pads the row).
inline void horizontal_arms(const std::uint8_t* row, int begin, int end, int max_arm, int tau, std::uint8_t* left,
                            std::uint8_t* right) {
  for (int x = begin; x < end; ++x) {
    int l = 0, r = 0;
    while (l < max_arm && std::abs(row[x - l - 1] - row[x]) < tau) ++l;
    while (r < max_arm && std::abs(row[x + r + 1] - row[x]) < tau) ++r;
    left[x - begin] = static_cast<std::uint8_t>(l < 1 ? 1 : l);
    right[x - begin] = static_cast<std::uint8_t>(r < 1 ? 1 : r);
  }
}

/// Up and down arms of columns [0, n) of the centre row of 2 max_arm + 1 rows.
inline void vertical_arms(const std::uint8_t* const* rows, int n, int max_arm, int tau, std::uint8_t* up,
                          std::uint8_t* down) {
  const std::uint8_t* centre = rows[max_arm];
  for (int x = 0; x < n; ++x) up[x] = down[x] = 0;
  // Distance by distance over the whole row, so the loop over x vectorises;
  // an arm grows only while every nearer pixel was similar.
  for (int k = 1; k <= max_arm; ++k) {
    const std::uint8_t* above = rows[max_arm - k];
    const std::uint8_t* below = rows[max_arm + k];
    for (int x = 0; x < n; ++x) {
      up[x] = static_cast<std::uint8_t>(up[x] + (up[x] == k - 1 && std::abs(above[x] - centre[x]) < tau));
      down[x] = static_cast<std::uint8_t>(down[x] + (down[x] == k - 1 && std::abs(below[x] - centre[x]) < tau));
    }
  }
  for (int x = 0; x < n; ++x) {
    if (up[x] < 1) up[x] = 1;
    if (down[x] < 1) down[x] = 1;
  }
}

/// Row masks of the vertical segments: masks[i * n + x] = 0xFF when row i
/// (0..2 max_arm, centre max_arm) lies in column x's vertical segment, else 0.
/// They do not depend on the disparity, so a block computes them once per row.
inline void vertical_masks(const std::uint8_t* up, const std::uint8_t* down, int n, int max_arm, std::uint8_t* masks) {
  for (int i = 0; i <= 2 * max_arm; ++i) {
    const int off = i - max_arm;
    std::uint8_t* m = masks + std::size_t(i) * n;
    for (int x = 0; x < n; ++x) m[x] = (off < 0 ? -off <= up[x] : off <= down[x]) ? 0xFF : 0;
  }
}

}  // namespace stereovp::kernels::cross
