// Census pipeline kernels beside OpenCV StereoBM and StereoSGBM on the
// Middlebury Aloe pair, same images, same run, same metric (tools/eval):
// bad-1, bad-2, density and single-thread wall time per frame.
//
//   accuracy_aloe [--size WxH]... [--repeat N] [--save DIR]
//
// Default sizes: 385x333 (x0.3, where D = 64 covers every Aloe disparity) and
// 640x480 (the VP's frame; 4% of the known disparities exceed 64 there).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include "bench/aloe_data.h"
#include "models/kernels/pipeline.h"
#include "tools/eval.h"

namespace stereovp::bench {
namespace {

struct Method {
  std::string name;
  std::function<cv::Mat(const AloePair&)> run;
  eval::EvalOptions options;  // GT scale filled in per size
};

double median_ms(const std::function<void()>& fn, int repeat) {
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const auto dt = std::chrono::steady_clock::now() - t0;
    ms.push_back(std::chrono::duration<double, std::milli>(dt).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

Method census_method(int delta) {
  Method m;
  kernels::PipelineParams p;
  p.lr_delta = delta;
  m.name = "census pipeline kernels, delta " + std::to_string(delta);
  auto pipeline = std::make_shared<kernels::CensusPipeline>(p);  // buffers reused across runs
  m.run = [pipeline](const AloePair& a) {
    // The Mat <-> Image copies are not hardware but cheap; they are timed too.
    return to_mat(pipeline->run(to_image(a.left), to_image(a.right)));
  };
  m.options.invalid_estimate = {static_cast<double>(p.invalid())};
  return m;
}

Method opencv_method(const std::string& name, cv::Ptr<cv::StereoMatcher> matcher) {
  Method m;
  m.name = name;
  m.run = [matcher](const AloePair& a) {
    cv::Mat disp;
    matcher->compute(a.left, a.right, disp);
    return disp;
  };
  m.options.scale_estimate = 1.0 / 16;  // Q12.4; invalid = (minDisparity-1)*16 < 0
  return m;
}

std::vector<Method> methods() {
  auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 63, 10, 100, 32);
  return {census_method(2), census_method(1),
          opencv_method("OpenCV StereoBM, 64 disp, 9x9", cv::StereoBM::create(64, 9)),
          opencv_method("OpenCV StereoSGBM, 64 disp, 5x5", sgbm)};
}

void describe(const AloePair& a, int max_d) {
  int known = 0, above = 0;
  double max_px = 0;
  for (int y = 0; y < a.gt.rows; ++y) {
    for (int x = 0; x < a.gt.cols; ++x) {
      const int raw = a.gt.at<std::uint8_t>(y, x);
      if (raw == 0) continue;
      ++known;
      max_px = std::max(max_px, raw * a.gt_scale);
      above += raw * a.gt_scale > max_d;
    }
  }
  std::printf("\nAloe %dx%d: GT x%.4f, max disparity %.1f px, %.2f%% of %d known pixels "
              "above D=%d\n",
              a.left.cols, a.left.rows, a.gt_scale, max_px, known ? 100.0 * above / known : 0.0,
              known, max_d);
}

void run_size(cv::Size size, int repeat, const std::string& save_dir) {
  const AloePair a = load_aloe(size.width, size.height);
  describe(a, kernels::PipelineParams{}.max_disparity);
  std::printf("%-34s %8s %8s %8s %10s\n", "method", "bad-1", "bad-2", "density", "ms/frame");
  for (Method& m : methods()) {
    cv::Mat disp = m.run(a);
    const double ms = median_ms([&] { disp = m.run(a); }, repeat);
    m.options.scale_gt = a.gt_scale;
    const eval::EvalResult r = eval::evaluate(disp, a.gt, m.options);
    std::printf("%-34s %7.2f%% %7.2f%% %7.2f%% %10.2f\n", m.name.c_str(), r.bad1, r.bad2,
                r.density, ms);
    if (!save_dir.empty() && disp.type() == CV_8U && m.name.find("delta 2") != std::string::npos) {
      const std::string tag = std::to_string(size.width) + "x" + std::to_string(size.height);
      cv::imwrite(save_dir + "/census_" + tag + ".png", disp);
      cv::imwrite(save_dir + "/aloe_gt_" + tag + ".png", a.gt);
    }
  }
}

}  // namespace
}  // namespace stereovp::bench

int main(int argc, char** argv) {
  std::vector<cv::Size> sizes;
  int repeat = 5;
  std::string save_dir;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    int w = 0, h = 0;
    if (flag == "--size" && std::sscanf(value.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
      sizes.emplace_back(w, h);
    } else if (flag == "--repeat" && std::stoi(value) > 0) {
      repeat = std::stoi(value);
    } else if (flag == "--save") {
      save_dir = value;
    } else {
      std::cerr << "usage: accuracy_aloe [--size WxH]... [--repeat N] [--save DIR]\n";
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::cerr << "usage: accuracy_aloe [--size WxH]... [--repeat N] [--save DIR]\n";
    return 2;
  }
  if (sizes.empty()) sizes = {{385, 333}, {640, 480}};
  cv::setNumThreads(1);  // the kernels are single-threaded; compare like with like
  std::printf("single thread, median of %d runs; census invalid = 65, OpenCV invalid < 0\n",
              repeat);
  try {
    for (cv::Size s : sizes) stereovp::bench::run_size(s, repeat, save_dir);
  } catch (const std::exception& e) {
    std::cerr << "accuracy_aloe: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
