// Event sources of a stereo pair of DVS sensors, deterministic (the RDS from its seed):
//
// * the seed's dynamic random-dot stereogram (seeds/004, Fig. 14): a
//   disparity image of a wireframe cube on a background, random black/white
//   dots, every pixel flipping with probability p at each update (100 Hz);
//   the right image is the left shifted by the disparity (nearer dots win,
//   uncovered right pixels have dots of their own); a flip is one event of
//   the new polarity;
// * a stereo image pair with ground truth (Middlebury Aloe) moved by small
//   saccades: frames rendered at `frame_rate` along a triangle of
//   `saccade_amplitude` pixels, converted to events by the log-intensity
//   contrast-threshold model (ln(I + 8), threshold C, events at the times the
//   log intensity crosses each C step, interpolated linearly between frames,
//   none within `refractory` of the pixel's previous event).
//
// Each sensor reads its events out in order, at most `readout_rate` per
// second (an AER bus), so an event's time stamp is max(its time, the previous
// read-out + 1/rate), in whole microseconds. Every left event carries the
// scene's ground-truth disparity at its pixel (unknown where the point is
// occluded in the right view or the GT has none); right events carry none.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "models/kernels/aer.h"
#include "models/kernels/image.h"

namespace stereovp::kernels {

/// @brief The random-dot stereogram's parameters.
struct RdsParams {
  int width = 250, height = 250;
  std::uint64_t seed = 1;
  std::int64_t duration_ps = 100000000000;  ///< events before this time
  std::uint64_t update_hz = 100;           ///< RDS updates per second
  double flip_probability = 0.2;
  int background = 2, cube_far = 5, cube_near = 12;  ///< disparities
  std::uint64_t readout_rate = 12000000;  ///< events per second per sensor
};

/// The wireframe cube's disparity image (background where no edge is).
Image8 rds_disparity(const RdsParams& p);
/// Both sensors' events in processing order, left events with ground truth.
std::vector<aer::Event> rds_events(const RdsParams& p);

/// @brief An image pair moved by saccades and seen by a DVS.
struct SaccadeParams {
  std::int64_t duration_ps = 100000000000;
  double contrast_threshold = 0.15;     ///< C, in ln units
  std::int64_t refractory_ps = 100000000;
  double saccade_amplitude = 3.0;       ///< pixels, side of the triangle
  std::int64_t saccade_ps = 30000000000;  ///< one side of the triangle
  std::uint64_t frame_rate = 2000;      ///< rendered frames per second
  std::uint64_t readout_rate = 12000000;
};

/// Box-filter resampling to w x h (each output pixel the area-weighted mean of
/// the input it covers, as OpenCV's INTER_AREA), rounded to nearest.
Image8 resize_area(const Image8& in, int w, int h);
/// Ground truth to w x h: nearest sample, values scaled by w / in.width
/// (disparities are horizontal), 0 (unknown) kept.
Image8 resize_ground_truth(const Image8& gt, int w, int h);
/// The saccade offset (x, y) in pixels at time t (a triangle, repeated).
void saccade_offset(const SaccadeParams& p, double t_us, double& ox, double& oy);
/// Events of the pair (left and right of the sensor's size; gt: left ground
/// truth at that size, 0 = unknown) in processing order.
std::vector<aer::Event> saccade_events(const SaccadeParams& p, const Image8& left, const Image8& right,
                                       const Image8& gt);

/// @brief One DVS pixel's contrast memory: the log intensity of its last
/// level crossing, and the time of its last emitted event.
struct DvsPixel {
  double reference = 0;
  double last_event_us = -1e300;
};

/// Level crossings of a pixel whose log intensity goes linearly from `a` at
/// t0 to `b` at t1 (us): each step of C from the reference is one event of
/// its sign at the interpolated time; an event within `refractory_us` of the
/// previous emitted one is lost, the reference still follows (as ESIM).
/// Appends (time, polarity) pairs.
void contrast_crossings(DvsPixel& px, double a, double b, double t0, double t1, double c, double refractory_us,
                        std::vector<std::pair<double, int>>& out);

/// Time stamps after an AER read-out of `rate` events per second: events of
/// one sensor in the order their pixels fire, times in (fractional) us.
void read_out(std::vector<aer::Event>& events, const std::vector<double>& times_us, std::uint64_t rate);

}  // namespace stereovp::kernels
