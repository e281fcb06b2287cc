// Hamming-distance correlation with winner-take-all, both directions at once.
//
// Left-to-right (reference = left): D_LR(x) = argmin over d in 0..D with
// x-d >= 0 of popcount(L[x] ^ R[x-d]). Right-to-left (reference = right):
// D_RL(x) = argmin over d in 0..D with x+d < W of popcount(R[x] ^ L[x+d]).
// Candidates outside the image are skipped (not replicated), so D_LR(x) <= x
// and D_RL(x) <= W-1-x; d = 0 always exists, so every pixel gets a disparity.
// Ties: the smallest d wins (scan d upwards, replace only on strictly lower
// cost). Rows are independent: no line buffers, one output line per input line.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/image.h"
#include "models/kernels/simd.h"

namespace stereovp::kernels {

/// @brief Parameters of the correlation block.
struct CorrelationParams {
  int max_disparity = 64;  ///< D: candidates 0..D inclusive; 0..254 so D+1 fits 8 bits
  void validate() const;
};

/// Both disparity maps of one pair, 8-bit, values 0..D.
struct DisparityPair {
  Image8 left_to_right;
  Image8 right_to_left;
};

/// Instruction set of the cost loop (simd.h); Auto picks the best the CPU has.
using CorrelationIsa = KernelIsa;
inline bool correlation_isa_supported(CorrelationIsa isa) { return kernel_isa_supported(isa); }

/// Row kernel: one census row of each image in, one row of each map out.
class CorrelationRowKernel {
 public:
  CorrelationRowKernel(const CorrelationParams& p, int width,
                       CorrelationIsa isa = CorrelationIsa::Auto);
  void operator()(const std::uint64_t* left, const std::uint64_t* right, std::uint8_t* lr,
                  std::uint8_t* rl);

 private:
  using KeysFn = void (*)(const std::uint64_t*, const std::uint64_t*, int, int, std::uint16_t*,
                          std::uint16_t*);
  int max_d_, width_;
  KeysFn keys_;
  std::vector<std::uint16_t> best_lr_, best_rl_;  // (cost << 8 | d) minimum per pixel
};

/// Frame form; the census images must have the same size.
DisparityPair correlate(const CensusImage& left, const CensusImage& right,
                        const CorrelationParams& p, CorrelationIsa isa = CorrelationIsa::Auto);
/// Frame form into reused images.
void correlate(const CensusImage& left, const CensusImage& right, const CorrelationParams& p,
               DisparityPair& out, CorrelationIsa isa = CorrelationIsa::Auto);

/// @brief Line-streaming form: push() one census line of each image; the two
/// disparity lines of that row are returned at once (valid until the next push).
class CorrelationStream {
 public:
  struct Lines {
    const std::uint8_t* left_to_right;
    const std::uint8_t* right_to_left;
  };
  CorrelationStream(const CorrelationParams& p, int width);
  Lines push(const std::uint64_t* left_line, const std::uint64_t* right_line);

 private:
  CorrelationRowKernel kernel_;
  std::vector<std::uint8_t> lr_, rl_;
};

}  // namespace stereovp::kernels
