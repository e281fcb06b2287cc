#include "models/kernels/pipeline.h"

#include <stdexcept>

namespace stereovp::kernels {

void census_pipeline_stages(const Image8& left, const Image8& right, const PipelineParams& p,
                            PipelineStages& s) {
  if (left.width != right.width || left.height != right.height) {
    throw std::invalid_argument("census pipeline: left and right images differ in size");
  }
  mean_filter(left, p.mean(), s.mean_left);
  mean_filter(right, p.mean(), s.mean_right);
  census_transform(s.mean_left, p.census(), s.census_left);
  census_transform(s.mean_right, p.census(), s.census_right);
  correlate(s.census_left, s.census_right, p.correlation(), s.raw);
  validate_lr(s.raw.left_to_right, s.raw.right_to_left, p.validation(), s.validated);
  median_filter(s.validated, p.median(), s.disparity);
}

PipelineStages census_pipeline_stages(const Image8& left, const Image8& right,
                                      const PipelineParams& p) {
  PipelineStages s;
  census_pipeline_stages(left, right, p, s);
  return s;
}

Image8 census_pipeline(const Image8& left, const Image8& right, const PipelineParams& p) {
  return census_pipeline_stages(left, right, p).disparity;
}

}  // namespace stereovp::kernels
