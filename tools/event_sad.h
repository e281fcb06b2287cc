// The plain event-SAD baseline of seeds/004 section 5, written as a
// reference to score the spiking network against: no coincidence timing, no
// cooperation, no inhibition, no polarity gating, just the minimum SAD.
//
// Each sensor keeps a signed event image: +1 (ON) or -1 (OFF) at a pixel
// whose last event lies within `window` of the matching time, 0 elsewhere.
// Every left event (x, y, t) is matched once the stream has passed t + lag
// (both sensors' events up to then are in the images): the disparity is the
// d in 0..D minimising
//   SAD(d) = sum over |i|, |j| <= r of |L(x + i, y + j) - R(x + i - d, y + j)|
// (pixels outside either sensor count 0), the smallest d on ties. One
// disparity event per left event, with its polarity.
#pragma once

#include <cstdint>
#include <vector>

#include "models/kernels/aer.h"

namespace stereovp::eval {

/// @brief The baseline's parameters.
struct EventSadParams {
  int width = 250, height = 250;
  int max_disparity = 15;
  int radius = 2;                           ///< (2r + 1)^2 window
  std::int64_t window_ps = 2'000'000'000;   ///< an event stays in its image this long
  std::int64_t lag_ps = 2'000'000'000;      ///< events after the left one still seen
  void validate() const;                    ///< std::invalid_argument naming the bad parameter
};

/// Disparity events of the recording (sorted first), one per left event inside the sensor.
std::vector<kernels::aer::DisparityEvent> run_event_sad(const EventSadParams& p,
                                                        std::vector<kernels::aer::Event> events);

}  // namespace stereovp::eval
