// Wall time per 640x480 frame of the census pipeline kernels (single thread),
// whole pipeline and block by block, with OpenCV's StereoBM/SGBM on the same
// frame (also pinned to one thread) as the software peers.
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include "bench/aloe_data.h"
#include "models/kernels/pipeline.h"

namespace stereovp::bench {
namespace {

using namespace stereovp::kernels;

struct Frame {
  AloePair aloe = load_aloe(640, 480);
  Image8 left = to_image(aloe.left), right = to_image(aloe.right);
  PipelineParams params;
  PipelineStages stages = census_pipeline_stages(left, right, params);
};

const Frame& frame() {
  static const Frame f;
  return f;
}

void set_pixels(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * 640 * 480);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

void BM_CensusPipeline(benchmark::State& state) {
  const Frame& f = frame();
  CensusPipeline pipeline(f.params);  // steady state: buffers reused frame after frame
  for (auto _ : state) benchmark::DoNotOptimize(pipeline.run(f.left, f.right));
  set_pixels(state);
}
BENCHMARK(BM_CensusPipeline)->Unit(benchmark::kMillisecond);

// The one-call form, allocating its intermediate images every frame.
void BM_CensusPipelineAllocating(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(census_pipeline(f.left, f.right, f.params));
  set_pixels(state);
}
BENCHMARK(BM_CensusPipelineAllocating)->Unit(benchmark::kMillisecond);

void BM_MeanFilter3x3(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(mean_filter(f.left, f.params.mean()));
  set_pixels(state);
}
BENCHMARK(BM_MeanFilter3x3)->Unit(benchmark::kMillisecond);

void BM_Census7x7(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) {
    benchmark::DoNotOptimize(census_transform(f.stages.mean_left, f.params.census()));
  }
  set_pixels(state);
}
BENCHMARK(BM_Census7x7)->Unit(benchmark::kMillisecond);

void BM_CorrelationD64(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        correlate(f.stages.census_left, f.stages.census_right, f.params.correlation()));
  }
  set_pixels(state);
}
BENCHMARK(BM_CorrelationD64)->Unit(benchmark::kMillisecond);

void BM_Validation(benchmark::State& state) {
  const Frame& f = frame();
  const DisparityPair& raw = f.stages.raw;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        validate_lr(raw.left_to_right, raw.right_to_left, f.params.validation()));
  }
  set_pixels(state);
}
BENCHMARK(BM_Validation)->Unit(benchmark::kMillisecond);

void BM_Median3x3(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) {
    benchmark::DoNotOptimize(median_filter(f.stages.validated, f.params.median()));
  }
  set_pixels(state);
}
BENCHMARK(BM_Median3x3)->Unit(benchmark::kMillisecond);

void BM_OpenCvStereoBM(benchmark::State& state) {
  const Frame& f = frame();
  cv::setNumThreads(1);
  auto bm = cv::StereoBM::create(64, 9);
  cv::Mat disp;
  for (auto _ : state) bm->compute(f.aloe.left, f.aloe.right, disp);
  set_pixels(state);
}
BENCHMARK(BM_OpenCvStereoBM)->Unit(benchmark::kMillisecond);

void BM_OpenCvStereoSGBM(benchmark::State& state) {
  const Frame& f = frame();
  cv::setNumThreads(1);
  auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25);
  cv::Mat disp;
  for (auto _ : state) sgbm->compute(f.aloe.left, f.aloe.right, disp);
  set_pixels(state);
}
BENCHMARK(BM_OpenCvStereoSGBM)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stereovp::bench

BENCHMARK_MAIN();
