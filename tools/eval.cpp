#include "tools/eval.h"

#include "tools/pcm.h"
#include "tools/pfm.h"
#include "tools/cli_number.h"
#include "platform/image_format.h"
#include "tools/read_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace stereovp::eval {

namespace {

void check_input(const cv::Mat& m, const char* what) {
  const int d = m.depth();
  const bool ok_depth = d == CV_8U || d == CV_16U || d == CV_16S || d == CV_32S ||
                        d == CV_32F || d == CV_64F;
  if (m.empty() || m.channels() != 1 || !ok_depth) {
    throw std::invalid_argument(std::string("eval: ") + what +
                                " must be a non-empty single-channel 8/16/32-bit or float image");
  }
}

bool estimate_invalid(double raw, const EvalOptions& opt) {
  if (!std::isfinite(raw)) return true;
  if (opt.negative_estimate_invalid && raw < 0) return true;
  for (double v : opt.invalid_estimate) {
    if (raw == v) return true;
  }
  return false;
}

double percent(std::int64_t n, std::int64_t total) {
  return total == 0 ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(total);
}

}  // namespace

EvalResult evaluate(const cv::Mat& estimate, const cv::Mat& gt, const EvalOptions& opt) {
  check_input(estimate, "estimate");
  check_input(gt, "ground truth");
  if (estimate.size() != gt.size()) {
    throw std::invalid_argument("eval: estimate is " + std::to_string(estimate.cols) + "x" +
                                std::to_string(estimate.rows) + " but ground truth is " +
                                std::to_string(gt.cols) + "x" + std::to_string(gt.rows));
  }
  cv::Mat est64, gt64;
  estimate.convertTo(est64, CV_64F);
  gt.convertTo(gt64, CV_64F);
  EvalResult r;
  for (int y = 0; y < gt64.rows; ++y) {
    const double* e = est64.ptr<double>(y);
    const double* g = gt64.ptr<double>(y);
    for (int x = 0; x < gt64.cols; ++x) {
      // Middlebury 2014 marks unknown disparities inf; NaN is no better.
      if (g[x] == opt.invalid_gt || !std::isfinite(g[x])) continue;
      ++r.valid_gt;
      if (estimate_invalid(e[x], opt)) {
        ++r.bad1_count;
        ++r.bad2_count;
        continue;
      }
      ++r.valid_estimate;
      const double err = std::abs(e[x] * opt.scale_estimate - g[x] * opt.scale_gt);
      r.bad1_count += err > 1.0;
      r.bad2_count += err > 2.0;
      r.within10_count += err <= 10.0;
    }
  }
  r.bad1 = percent(r.bad1_count, r.valid_gt);
  r.bad2 = percent(r.bad2_count, r.valid_gt);
  r.density = percent(r.valid_estimate, r.valid_gt);
  r.within10 = percent(r.within10_count, r.valid_gt);
  return r;
}

cv::Mat resize_ground_truth(const cv::Mat& gt, cv::Size size) {
  cv::Mat out;
  cv::resize(gt, out, size, 0, 0, cv::INTER_NEAREST);
  return out;
}

std::string format_result(const EvalResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "bad-1 %6.2f%%  bad-2 %6.2f%%  density %6.2f%%  (%lld valid-GT pixels)  within-10 %6.2f%%",
                r.bad1, r.bad2, r.density, static_cast<long long>(r.valid_gt), r.within10);
  return buf;
}

using tools::parse_number;

namespace {

cv::Mat read_unchanged(const std::string& flag, const std::string& path) {
  if (is_pfm(path)) {
    try {
      return read_pfm(path);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(flag + ": " + e.what());
    }
  }
  cv::Mat m = tools::read_image(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (m.empty())
    throw std::invalid_argument(flag + ": cannot read image '" + path + "' (expected a PFM, " +
                                kDecodableImageFormats + " file)");
  return m;
}

}  // namespace

int run_eval_cli(const std::vector<std::string>& args) {
  if (std::find(args.begin(), args.end(), "--events") != args.end()) return run_pcm_cli(args);
  try {
    std::string est_path, gt_path;
    EvalOptions opt;
    bool gt_scale_given = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (i + 1 >= args.size()) throw std::invalid_argument(a + ": missing value");
      const std::string& v = args[++i];
      if (a == "--disparity") {
        est_path = v;
      } else if (a == "--gt") {
        gt_path = v;
      } else if (a == "--scale") {
        opt.scale_estimate = parse_number(a, v);
      } else if (a == "--gt-scale") {
        opt.scale_gt = parse_number(a, v);
        gt_scale_given = true;
      } else if (a == "--invalid") {
        opt.invalid_estimate.push_back(parse_number(a, v));
      } else {
        throw std::invalid_argument("unknown option '" + a + "'");
      }
    }
    if (est_path.empty() || gt_path.empty()) {
      throw std::invalid_argument("usage: eval --disparity D --gt G [--scale S] [--gt-scale S] "
                                  "[--invalid V]...");
    }
    const cv::Mat est = read_unchanged("--disparity", est_path);
    cv::Mat gt = read_unchanged("--gt", gt_path);
    if (gt.size() != est.size()) {
      if (!gt_scale_given) opt.scale_gt = static_cast<double>(est.cols) / gt.cols;
      gt = resize_ground_truth(gt, est.size());
    }
    std::cout << format_result(evaluate(est, gt, opt)) << "\n";
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "eval: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace stereovp::eval
