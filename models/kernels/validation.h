// Left-right consistency validation.
//
// out(x) = D_LR(x) when |D_LR(x) - D_RL(x - D_LR(x))| < delta, else the invalid
// value D+1. A lookup x - D_LR(x) outside the row, or any input value > D
// (already invalid), gives D+1. delta = 1 demands exact agreement. Rows are
// independent: no line buffers.
#pragma once

#include <cstdint>

#include "models/kernels/image.h"

namespace stereovp::kernels {

/// @brief Parameters of the left-right validation block.
struct ValidationParams {
  int max_disparity = 64;  ///< D, as in CorrelationParams; invalid output = D+1
  int delta = 2;           ///< keep when |D_LR - D_RL| < delta; 1..255
  std::uint8_t invalid() const { return static_cast<std::uint8_t>(max_disparity + 1); }
  void validate() const;
};

/// Row kernel: one row of each map in, one validated row out (width pixels).
void validate_row(const std::uint8_t* lr, const std::uint8_t* rl, int width,
                  const ValidationParams& p, std::uint8_t* out);

/// Frame form; the maps must have the same size.
Image8 validate_lr(const Image8& left_to_right, const Image8& right_to_left,
                   const ValidationParams& p);
/// Frame form into a reused image.
void validate_lr(const Image8& left_to_right, const Image8& right_to_left,
                 const ValidationParams& p, Image8& out);

/// @brief Line-streaming form: push() one line of each map, get the validated
/// line at once (valid until the next push).
class ValidationStream {
 public:
  ValidationStream(const ValidationParams& p, int width);
  const std::uint8_t* push(const std::uint8_t* lr_line, const std::uint8_t* rl_line);

 private:
  ValidationParams params_;
  int width_;
  Image8 line_;
};

}  // namespace stereovp::kernels
