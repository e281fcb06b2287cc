// The census stereo pipeline in frame form:
//   mean -> census (each side) -> two-way correlation -> validation -> median.
// Output: 8-bit disparity of the left image, invalid = D+1.
#pragma once

#include "models/kernels/census.h"
#include "models/kernels/correlation.h"
#include "models/kernels/image.h"
#include "models/kernels/mean_filter.h"
#include "models/kernels/median_filter.h"
#include "models/kernels/validation.h"

namespace stereovp::kernels {

/// @brief Census pipeline parameters; each one declared once, the per-block
/// params structs are derived from them. Defaults: the census pipeline of
/// DESIGN.md (3x3 mean, 7x7 census, D = 64, 3x3 median) and delta = 2
/// (keep a pixel whose two directions agree to within one pixel).
struct PipelineParams {
  int mean_size = 3;       ///< mean prefilter window, odd 1..15
  int census_size = 7;     ///< census window, odd 3..7
  int max_disparity = 64;  ///< D, candidates 0..D; invalid = D+1
  int lr_delta = 2;        ///< left-right threshold, keep when |D_LR - D_RL| < delta
  int median_size = 3;     ///< median postfilter window, odd 1..7

  MeanParams mean() const { return MeanParams{mean_size}; }
  CensusParams census() const { return CensusParams{census_size}; }
  CorrelationParams correlation() const { return CorrelationParams{max_disparity}; }
  ValidationParams validation() const { return ValidationParams{max_disparity, lr_delta}; }
  MedianParams median() const { return MedianParams{median_size}; }
  std::uint8_t invalid() const { return validation().invalid(); }
};

/// Every intermediate image, for tests that compare block by block.
struct PipelineStages {
  Image8 mean_left, mean_right;
  CensusImage census_left, census_right;
  DisparityPair raw;
  Image8 validated;
  Image8 disparity;  ///< final output
};

/// Runs all stages into `s`, reusing its images when the size matches;
/// left and right must have the same size.
void census_pipeline_stages(const Image8& left, const Image8& right, const PipelineParams& p,
                            PipelineStages& s);
PipelineStages census_pipeline_stages(const Image8& left, const Image8& right,
                                      const PipelineParams& p);

/// The final disparity only.
Image8 census_pipeline(const Image8& left, const Image8& right, const PipelineParams& p);

/// @brief Buffer owner for frame after frame: keeps every intermediate image
/// allocated, so a steady stream of frames allocates nothing.
class CensusPipeline {
 public:
  explicit CensusPipeline(const PipelineParams& p) : params_(p) {}
  /// Returns the disparity; valid until the next run().
  const Image8& run(const Image8& left, const Image8& right) {
    census_pipeline_stages(left, right, params_, stages_);
    return stages_.disparity;
  }
  const PipelineStages& stages() const { return stages_; }
  const PipelineParams& params() const { return params_; }

 private:
  PipelineParams params_;
  PipelineStages stages_;
};

}  // namespace stereovp::kernels
