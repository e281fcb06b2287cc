// The cooperative spiking stereo network (Osswald et al., seeds/004 section
// 3.2), event by event and bit-exact: leaky integrate-and-fire coincidence
// detectors (one pair per polarity) and disparity detectors with excitatory
// and inhibitory planes, mutual inhibition along both lines of sight, and the
// coincidence-gated output (filtered disparity events).
//
// Coordinates: a coincidence detector (CD) and a disparity detector (DD) sit
// at (x, y, d) of disparity space, x the LEFT pixel, d = x_L - x_R in 0..D
// (the seed writes d = x_R - x_L and a cyclopean x_L + x_R; c = 2x - d here).
//
// Arithmetic (what the hardware does): time in microseconds, potentials are
// unsigned integers of `potential_bits` (saturating), decay is the fixed-point
// exp(-dt/tau) of Decay below. Per input event (x, y, p, t) of one eye, for
// every d the CD (x_L, y, d, p) with x_L = x (left) or x + d (right) decays to
// t and adds `cd_weight`; at `cd_threshold` it fires and resets to 0. Two
// inputs fire it when they come within the temporal sensitivity
//   S = tau_c ln(1 / (theta_c / w - 1)),  1 < theta_c / w <= 2,
// one never does. A CD spike at (x, y, d) reaches the DDs
//   C+ (excitatory, + w_exc): (x + a, y + b, d),          |a|, |b| <= r
//   C- (inhibitory, - w_inh): (x + k, y + b, d + 2k), 0 < |k| <= r, |b| <= r
// (C- is the plane of constant cyclopean position 2x - d; its centre belongs
// to C+). A DD decays with tau_d, is clamped at 0 and fires at `dd_threshold`,
// resetting to 0; its spike takes `w_rec` from every other DD on its two lines
// of sight (same x_L, or same x_R = x - d), and becomes an output event when
// the CD at its own (x, y, d) fired within `filter_window` before (the seed's
// O = C ∩ D), with that CD's polarity (ON when both did).
// Processing order: input events as given (aer::sort_events), d ascending,
// C+ then C- targets row by row.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "models/kernels/aer.h"

namespace stereovp::kernels {

/// @brief exp(-dt / tau) applied to an integer potential: one multiply by a
/// 1024-entry Q16 table for dt mod 1024 us, one more per set bit of dt above
/// it (a ROM and a multiplier chain), each rounded to nearest; zero from
/// `horizon()` on, where even the largest potential has decayed below 1/2.
class Decay {
 public:
  Decay(std::int64_t tau_ps, std::uint32_t max_potential);
  std::uint32_t apply(std::uint32_t v, std::uint64_t dt_us) const;
  std::uint64_t horizon() const { return horizon_us_; }

 private:
  std::array<std::uint32_t, 1024> low_{};
  std::array<std::uint32_t, 64> high_{};  // exp(-2^k / tau) for k >= 10
  std::uint64_t horizon_us_ = 0;
};

/// @brief Network parameters (to become the accelerator block's config keys);
/// the defaults are the RDS settings of docs/FIDELITY.md.
struct SpikingStereoParams {
  int width = 250, height = 250;  ///< sensor size (events outside are dropped)
  int max_disparity = 15;         ///< D: disparities 0..D
  std::int64_t tau_c_ps = 4000000;   ///< CD leak time constant
  int cd_weight = 256;               ///< w: input synapse weight
  int cd_threshold = 320;            ///< theta_c, w < theta_c <= 2w
  std::int64_t tau_d_ps = 20000000000;  ///< DD leak time constant
  int dd_threshold = 1024;           ///< theta_d
  int w_exc = 256, w_inh = 256;      ///< C+ and C- weights
  int w_rec = 1024;                  ///< mutual inhibition; >= theta_d resets
  int radius = 1;                    ///< r of the C+ / C- windows
  std::int64_t filter_window_ps = 0; ///< CD spike to DD spike, for the output
  int potential_bits = 16;           ///< stored potential width (saturation)
  void validate() const;             ///< std::invalid_argument naming the bad parameter
  /// S = tau_c ln(1 / (theta_c / w - 1)) in microseconds (0 at theta_c = 2w).
  double sensitivity_us() const;
};

/// What one input event cost (the accelerator's timing and memory traffic).
struct EventWork {
  std::uint32_t cd_updates = 0;   ///< CDs read and written
  std::uint32_t cd_spikes = 0;
  std::uint32_t dd_updates = 0;   ///< DD inputs from CD spikes
  std::uint32_t dd_spikes = 0;
  std::uint32_t dd_inhibited = 0; ///< DDs reached by mutual inhibition
  std::uint32_t outputs = 0;
};

/// @brief Totals of a run.
struct SpikingStereoCounters {
  std::uint64_t events = 0, dropped = 0;  ///< processed; outside the sensor
  std::uint64_t cd_updates = 0, cd_spikes = 0, dd_updates = 0, dd_spikes = 0, dd_inhibited = 0, outputs = 0;
  void add(const EventWork& w);
  void add(const SpikingStereoCounters& run);
};

/// @brief The network's state and its event-driven update.
class SpikingStereo {
 public:
  explicit SpikingStereo(const SpikingStereoParams& p);
  /// Processes one event (time order, see aer::sort_events); appends the
  /// filtered disparity events it causes to `out`.
  EventWork process(const aer::Event& e, std::vector<aer::DisparityEvent>& out);
  const SpikingStereoParams& params() const { return p_; }
  const SpikingStereoCounters& counters() const { return counters_; }
  /// A membrane potential as an update at t would find it (decayed; 0 for a
  /// neuron outside the network): what the tests and the state dump read.
  std::uint32_t cd_potential(int polarity, int x, int y, int d, std::uint64_t t_us) const;
  std::uint32_t dd_potential(int x, int y, int d, std::uint64_t t_us) const;
  /// Neurons the state memory holds: CDs (x - d >= 0, both polarities) and DDs.
  std::uint64_t cd_neurons() const { return cd_count_; }
  std::uint64_t dd_neurons() const { return dd_count_; }
  /// Bits per neuron: potential, 32-bit last-update time, valid and fired flags.
  int neuron_bits() const { return p_.potential_bits + 32 + 2; }

 private:
  struct Neuron {
    std::uint32_t t = 0;       // last update, us
    std::uint16_t v = 0;
    std::uint8_t valid = 0;    // updated at least once
    std::uint8_t fired = 0;    // its last update was a spike
  };
  bool inside(int x, int y, int d) const {
    return y >= 0 && y < p_.height && d >= 0 && d <= p_.max_disparity && x < p_.width && x - d >= 0;
  }
  std::size_t cd_index(int p, int y, int x, int d) const {
    return ((std::size_t(p) * p_.height + y) * p_.width + x) * std::size_t(p_.max_disparity + 1) + d;
  }
  std::size_t dd_index(int y, int x, int d) const {
    return (std::size_t(y) * p_.width + x) * std::size_t(p_.max_disparity + 1) + d;
  }
  std::uint32_t decayed(const Neuron& n, const Decay& decay, std::uint32_t t) const;
  void coincidence(int x, int y, int d, std::uint32_t t, EventWork& w, std::vector<aer::DisparityEvent>& out);
  void dd_input(int x, int y, int d, int delta, std::uint32_t t, EventWork& w, std::vector<aer::DisparityEvent>& out);
  void dd_spike(int x, int y, int d, std::uint32_t t, EventWork& w, std::vector<aer::DisparityEvent>& out);
  void inhibit(int x, int y, int d, std::uint32_t t, EventWork& w);

  SpikingStereoParams p_;
  Decay decay_c_, decay_d_;
  std::uint32_t max_v_;
  std::uint64_t filter_us_;
  std::vector<Neuron> cd_, dd_;
  std::uint64_t cd_count_ = 0, dd_count_ = 0;
  SpikingStereoCounters counters_;
};

/// The whole network over a recording (sorted first): its filtered disparity events.
std::vector<aer::DisparityEvent> run_spiking_stereo(const SpikingStereoParams& p, std::vector<aer::Event> events,
                                                    SpikingStereoCounters* counters = nullptr);

}  // namespace stereovp::kernels
