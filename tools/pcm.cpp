#include "tools/pcm.h"

#include "platform/image_format.h"
#include "tools/read_image.h"
#include "tools/cli_number.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace stereovp::eval {

namespace aer = kernels::aer;

EventGroundTruth EventGroundTruth::from_events(const aer::Recording& r) {
  if (!r.has_ground_truth)
    throw std::invalid_argument("the recording carries no ground truth (its flags; docs/EVENTS.md)");
  EventGroundTruth g;
  g.width_ = r.width;
  g.height_ = r.height;
  g.history_.resize(std::size_t(r.width) * r.height);
  for (const aer::Event& e : r.events)
    if (e.eye == aer::Eye::left) g.history_[std::size_t(e.y) * r.width + e.x].emplace_back(e.t_us, e.gt);
  return g;
}

EventGroundTruth EventGroundTruth::from_map(const kernels::Image8& map, double scale) {
  EventGroundTruth g;
  g.width_ = map.width;
  g.height_ = map.height;
  g.map_ = map;
  g.scale_ = scale;
  return g;
}

double EventGroundTruth::at(int x, int y, std::uint64_t t_us) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
  if (!map_.empty()) {
    const int v = map_.at(x, y);
    return v ? v * scale_ : -1;
  }
  const auto& h = history_[std::size_t(y) * width_ + x];
  auto it = std::upper_bound(h.begin(), h.end(), t_us,
                             [](std::uint64_t t, const std::pair<std::uint64_t, std::uint8_t>& e) { return t < e.first; });
  if (it == h.begin()) return -1;
  --it;
  return it->second == aer::kUnknownDisparity ? -1 : it->second;
}

PcmResult pcm(const std::vector<aer::DisparityEvent>& events, const EventGroundTruth& gt) {
  PcmResult r;
  double error_sum = 0;
  for (const aer::DisparityEvent& e : events) {
    ++r.events;
    const double g = gt.at(e.x, e.y, e.t_us);
    if (g < 0) continue;
    ++r.with_gt;
    const double err = std::abs(double(e.d) - g);
    error_sum += err;
    for (std::size_t i = 0; i < kPcmDeltas.size(); ++i) r.correct[i] += err <= kPcmDeltas[i];
  }
  for (std::size_t i = 0; i < kPcmDeltas.size(); ++i)
    r.pcm[i] = r.with_gt ? 100.0 * double(r.correct[i]) / double(r.with_gt) : 0.0;
  r.mean_error = r.with_gt ? error_sum / double(r.with_gt) : 0.0;
  return r;
}

std::string format_pcm(const PcmResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "PCM(1) %6.2f%%  PCM(2) %6.2f%%  PCM(3) %6.2f%%  mean error %.2f px  (%lld of %lld events with ground truth)",
                r.pcm[0], r.pcm[1], r.pcm[2], r.mean_error, static_cast<long long>(r.with_gt),
                static_cast<long long>(r.events));
  return buf;
}

std::vector<aer::DisparityEvent> read_disparity_events(const std::string& path) {
  const std::vector<std::uint8_t> bytes = aer::read_file(path);
  return aer::read_disparity_stream(aer::from_bytes(bytes.data(), bytes.size() / 8 * 8), path);
}

namespace {

double parse_scale(const std::string& text) {
  const double v = tools::parse_number("--gt-scale", text);
  if (!(v > 0)) throw std::invalid_argument("--gt-scale: '" + text + "' is not a positive number");
  return v;
}

kernels::Image8 read_map(const std::string& path) {
  const cv::Mat m = tools::read_image(path, cv::IMREAD_GRAYSCALE);
  if (m.empty())
    throw std::invalid_argument("--gt: cannot read image '" + path + "' (expected a " + kDecodableImageFormats +
                                " file)");
  kernels::Image8 img(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) std::copy(m.ptr<std::uint8_t>(y), m.ptr<std::uint8_t>(y) + m.cols, img.row(y));
  return img;
}

}  // namespace

int run_pcm_cli(const std::vector<std::string>& args) {
  try {
    std::string events, gt_events, gt_map;
    double scale = 1;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (i + 1 >= args.size()) throw std::invalid_argument(a + ": missing value");
      const std::string& v = args[++i];
      if (a == "--events") events = v;
      else if (a == "--gt-events") gt_events = v;
      else if (a == "--gt") gt_map = v;
      else if (a == "--gt-scale") scale = parse_scale(v);
      else throw std::invalid_argument("unknown option '" + a + "' (with --events)");
    }
    if (events.empty() || gt_events.empty() == gt_map.empty())
      throw std::invalid_argument("usage: eval --events OUT (--gt-events RECORDING | --gt MAP [--gt-scale S])");
    const std::vector<aer::DisparityEvent> out = read_disparity_events(events);
    const EventGroundTruth gt = gt_map.empty() ? EventGroundTruth::from_events(aer::read_recording(gt_events))
                                               : EventGroundTruth::from_map(read_map(gt_map), scale);
    std::cout << format_pcm(pcm(out, gt)) << "\n";
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "eval: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace stereovp::eval
