// Accuracy of disparity EVENTS: the percentage of correct matches (PCM) of
// seeds/004 section 3.2.3, the one implementation used by `stereovp eval
// --events`, the benchmarks and the tests.
//
//   PCM(delta) = 100 / N_t * #{ events with |d - d_gt| <= delta },
//
// N_t = the disparity events whose ground truth is known. An event's ground
// truth is the disparity of the scene at its left pixel at its time: that of
// the most recent left input event at the pixel at or before it (event
// sources that know the scene stamp every left event, docs/EVENTS.md), or a
// static ground-truth map (value = disparity, 0 = unknown, times a scale).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "models/kernels/aer.h"
#include "models/kernels/image.h"

namespace stereovp::eval {

inline constexpr std::array<int, 3> kPcmDeltas = {1, 2, 3};

/// @brief PCM at delta 1, 2 and 3 with the counts behind it.
struct PcmResult {
  std::int64_t events = 0;        ///< disparity events scored
  std::int64_t with_gt = 0;       ///< N_t: of those, events with known ground truth
  std::array<std::int64_t, 3> correct{};  ///< |d - d_gt| <= delta
  std::array<double, 3> pcm{};    ///< percent of with_gt
  double mean_error = 0;          ///< mean |d - d_gt| over with_gt
};

/// @brief Where each disparity event's ground truth comes from.
class EventGroundTruth {
 public:
  /// The left events of a recording with ground truth (others are ignored).
  static EventGroundTruth from_events(const kernels::aer::Recording& r);
  /// A map of the left view: disparity = value * scale, 0 unknown.
  static EventGroundTruth from_map(const kernels::Image8& map, double scale);
  /// The ground-truth disparity in pixels at (x, y) at t; negative when unknown.
  double at(int x, int y, std::uint64_t t_us) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint8_t>>> history_;  // per pixel: (t, gt), in time order
  kernels::Image8 map_;
  double scale_ = 1;
};

PcmResult pcm(const std::vector<kernels::aer::DisparityEvent>& events, const EventGroundTruth& gt);

/// "PCM(1) 91.23%  PCM(2) 98.10%  PCM(3) 99.40%  mean error 0.41 px  (N of M events with ground truth)".
std::string format_pcm(const PcmResult& r);

/// Disparity events of a file of 64-bit words ending with an END word (a
/// dumped DDR buffer: whatever follows END is ignored); std::invalid_argument
/// naming the file.
std::vector<kernels::aer::DisparityEvent> read_disparity_events(const std::string& path);

/// `eval --events OUT (--gt-events REC | --gt MAP [--gt-scale S])`: prints
/// format_pcm. Returns 0, or 2 with a message on stderr.
int run_pcm_cli(const std::vector<std::string>& args);

}  // namespace stereovp::eval
