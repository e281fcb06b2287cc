// Wall time per 1920x1080 frame of the XfOpenCV block kernels (single thread)
// with 160 disparities, as the thesis system runs them, beside OpenCV's
// StereoBM and StereoSGBM on the same frame (pinned to one thread). Aloe
// resized to 1080p; rectification maps of a thesis-like camera.
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include "bench/aloe_data.h"
#include "models/kernels/rectify_map.h"
#include "models/kernels/remap.h"
#include "models/kernels/sgbm.h"
#include "models/kernels/stereo_bm.h"
#include "sw/lib/stereo_calibration.h"

namespace stereovp::bench {
namespace {

using namespace stereovp::kernels;

constexpr int kWidth = 1920, kHeight = 1080, kDisparities = 160;

struct Frame {
  AloePair aloe = load_aloe(kWidth, kHeight);
  Image8 left = to_image(aloe.left), right = to_image(aloe.right);
  RectifyMapInputs camera = thesis_like_camera();
  RectifyMaps maps = rectify_map(camera, map_params(), kWidth, kHeight);

  static RectifyMapParams map_params() {
    RectifyMapParams p;
    p.dist_coeffs = 5;
    return p;
  }
  static RectifyMapInputs thesis_like_camera() {
    const cv::Matx33d k(1862.76, 0, 956.97, 0, 1927.2, 535.796, 0, 0, 1), knew(1850, 0, 960, 0, 1850, 540, 0, 0, 1);
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(0.0011, -0.0235, -0.0025), r);
    const cv::Matx33d ir = (knew * r).inv();
    const double dist[5] = {-0.362, 0.0724, 0.0011, -0.0007, 0.0015};
    RectifyMapInputs in;
    for (int i = 0; i < 9; ++i) {
      in.camera[i] = stereo_fixed_word(k.val[i], 20);
      in.inv_rotation[i] = stereo_fixed_word(ir.val[i], 20);
    }
    for (int i = 0; i < 5; ++i) in.dist[i] = stereo_fixed_word(dist[i], 20);
    return in;
  }
};

const Frame& frame() {
  static const Frame f;
  return f;
}

void per_frame(benchmark::State& state) {
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_XfStereoBM(benchmark::State& state) {
  const Frame& f = frame();
  StereoBMParams p;
  p.window = 15, p.num_disparities = kDisparities;
  const KernelIsa isa = state.range(0) ? KernelIsa::Auto : KernelIsa::Generic;
  for (auto _ : state) benchmark::DoNotOptimize(stereo_bm(f.left, f.right, p, isa));
  per_frame(state);
}
BENCHMARK(BM_XfStereoBM)->Arg(1)->Arg(0)->ArgName("simd")->Unit(benchmark::kMillisecond);

void BM_XfSgbm(benchmark::State& state) {
  const Frame& f = frame();
  SgbmParams p;
  p.num_disparities = kDisparities, p.directions = 4;
  const KernelIsa isa = state.range(0) ? KernelIsa::Auto : KernelIsa::Generic;
  for (auto _ : state) benchmark::DoNotOptimize(sgbm(f.left, f.right, p, isa));
  per_frame(state);
}
BENCHMARK(BM_XfSgbm)->Arg(1)->Arg(0)->ArgName("simd")->Unit(benchmark::kMillisecond);

void BM_XfRemapBilinear(benchmark::State& state) {
  const Frame& f = frame();
  RemapParams p;
  p.win_rows = 64;
  for (auto _ : state) benchmark::DoNotOptimize(remap(f.left, f.maps.x, f.maps.y, p));
  per_frame(state);
}
BENCHMARK(BM_XfRemapBilinear)->Unit(benchmark::kMillisecond);

void BM_XfRectifyMap(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(rectify_map(f.camera, Frame::map_params(), kWidth, kHeight));
  per_frame(state);
}
BENCHMARK(BM_XfRectifyMap)->Unit(benchmark::kMillisecond);

void BM_OpenCvStereoBM(benchmark::State& state) {
  const Frame& f = frame();
  cv::setNumThreads(1);
  auto bm = cv::StereoBM::create(kDisparities, 15);
  bm->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);
  cv::Mat disp;
  for (auto _ : state) bm->compute(f.aloe.left, f.aloe.right, disp);
  per_frame(state);
}
BENCHMARK(BM_OpenCvStereoBM)->Unit(benchmark::kMillisecond);

// OpenCV's default MODE_SGBM (5 paths) with xf's penalties.
void BM_OpenCvStereoSGBM(benchmark::State& state) {
  const Frame& f = frame();
  cv::setNumThreads(1);
  auto sgbm = cv::StereoSGBM::create(0, kDisparities, 5, 20, 40);
  cv::Mat disp;
  for (auto _ : state) sgbm->compute(f.aloe.left, f.aloe.right, disp);
  per_frame(state);
}
BENCHMARK(BM_OpenCvStereoSGBM)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stereovp::bench

BENCHMARK_MAIN();
