#include "models/kernels/spiking_stereo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stereovp::kernels {

namespace {

constexpr int kLowBits = 10;
constexpr std::uint64_t kLowMask = (1u << kLowBits) - 1;
constexpr double kOne = 65536.0;  // Q16

std::uint32_t q16(double x) { return static_cast<std::uint32_t>(std::llround(x * kOne)); }

std::uint32_t mul(std::uint32_t v, std::uint32_t m) {
  return static_cast<std::uint32_t>((std::uint64_t{v} * m + 0x8000u) >> 16);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("spiking stereo: " + what);
}

}  // namespace

Decay::Decay(std::int64_t tau_ps, std::uint32_t max_potential) {
  require(tau_ps >= 1000000, "a time constant must be at least 1 us");
  const double tau_us = double(tau_ps) / 1e6;
  for (std::size_t i = 0; i < low_.size(); ++i) low_[i] = q16(std::exp(-double(i) / tau_us));
  for (std::size_t k = kLowBits; k < high_.size(); ++k) high_[k] = q16(std::exp(-std::ldexp(1.0, int(k)) / tau_us));
  // Below 1/2 the rounded potential is 0: max * exp(-dt/tau) < 1/2 from here on.
  horizon_us_ = static_cast<std::uint64_t>(std::ceil(tau_us * std::log(2.0 * max_potential + 2.0)));
}

std::uint32_t Decay::apply(std::uint32_t v, std::uint64_t dt_us) const {
  if (dt_us >= horizon_us_) return 0;
  v = mul(v, low_[dt_us & kLowMask]);
  for (std::uint64_t rest = dt_us >> kLowBits, k = kLowBits; rest && v; rest >>= 1, ++k)
    if (rest & 1) v = mul(v, high_[k]);
  return v;
}

void SpikingStereoParams::validate() const {
  require(width >= 1 && height >= 1 && width <= aer::kMaxSensorSize && height <= aer::kMaxSensorSize,
          "sensor size " + std::to_string(width) + "x" + std::to_string(height) + " outside 1..2048");
  require(max_disparity >= 0 && max_disparity <= 255, "max_disparity must be 0..255");
  require(potential_bits >= 8 && potential_bits <= 16, "potential_bits must be 8..16");
  const int vmax = (1 << potential_bits) - 1;
  require(cd_weight >= 1 && cd_threshold > cd_weight && cd_threshold <= 2 * cd_weight && cd_threshold <= vmax,
          "cd_threshold " + std::to_string(cd_threshold) + " must be above cd_weight " + std::to_string(cd_weight) +
              " and at most twice it (two input spikes fire a CD, one never does)");
  require(dd_threshold >= 1 && dd_threshold <= vmax, "dd_threshold must be 1..2^potential_bits - 1");
  require(w_exc >= 0 && w_inh >= 0 && w_rec >= 0, "weights must not be negative");
  require(radius >= 0 && radius <= 8, "radius must be 0..8");
  require(filter_window_ps >= 0, "filter_window must not be negative");
}

double SpikingStereoParams::sensitivity_us() const {
  const double ratio = double(cd_threshold) / double(cd_weight);
  return double(tau_c_ps) / 1e6 * std::log(1.0 / (ratio - 1.0));
}

void SpikingStereoCounters::add(const EventWork& w) {
  ++events;
  cd_updates += w.cd_updates;
  cd_spikes += w.cd_spikes;
  dd_updates += w.dd_updates;
  dd_spikes += w.dd_spikes;
  dd_inhibited += w.dd_inhibited;
  outputs += w.outputs;
}

void SpikingStereoCounters::add(const SpikingStereoCounters& run) {
  events += run.events;
  dropped += run.dropped;
  cd_updates += run.cd_updates;
  cd_spikes += run.cd_spikes;
  dd_updates += run.dd_updates;
  dd_spikes += run.dd_spikes;
  dd_inhibited += run.dd_inhibited;
  outputs += run.outputs;
}

SpikingStereo::SpikingStereo(const SpikingStereoParams& p)
    : p_((p.validate(), p)),
      decay_c_(p.tau_c_ps, (1u << p.potential_bits) - 1),
      decay_d_(p.tau_d_ps, (1u << p.potential_bits) - 1),
      max_v_((1u << p.potential_bits) - 1),
      filter_us_(static_cast<std::uint64_t>(p.filter_window_ps / 1000000)) {
  const std::size_t d1 = std::size_t(p_.max_disparity) + 1;
  cd_.resize(2 * std::size_t(p_.height) * p_.width * d1);
  dd_.resize(std::size_t(p_.height) * p_.width * d1);
  for (int d = 0; d <= p_.max_disparity; ++d) dd_count_ += std::uint64_t(std::max(0, p_.width - d)) * p_.height;
  cd_count_ = 2 * dd_count_;
}

std::uint32_t SpikingStereo::decayed(const Neuron& n, const Decay& decay, std::uint32_t t) const {
  return n.valid ? decay.apply(n.v, std::uint64_t(t - n.t)) : 0;
}

std::uint32_t SpikingStereo::cd_potential(int polarity, int x, int y, int d, std::uint64_t t_us) const {
  if (!inside(x, y, d) || (polarity & ~1)) return 0;
  return decayed(cd_[cd_index(polarity, y, x, d)], decay_c_, static_cast<std::uint32_t>(t_us));
}

std::uint32_t SpikingStereo::dd_potential(int x, int y, int d, std::uint64_t t_us) const {
  if (!inside(x, y, d)) return 0;
  return decayed(dd_[dd_index(y, x, d)], decay_d_, static_cast<std::uint32_t>(t_us));
}

EventWork SpikingStereo::process(const aer::Event& e, std::vector<aer::DisparityEvent>& out) {
  EventWork w;
  if (e.x >= p_.width || e.y >= p_.height) {
    ++counters_.dropped;
    return w;
  }
  const std::uint32_t t = static_cast<std::uint32_t>(e.t_us);
  const int p = e.polarity & 1;
  for (int d = 0; d <= p_.max_disparity; ++d) {
    const int x = e.eye == aer::Eye::left ? e.x : e.x + d;
    if (x >= p_.width || x - d < 0) continue;
    Neuron& n = cd_[cd_index(p, e.y, x, d)];
    const std::uint32_t v = decayed(n, decay_c_, t) + std::uint32_t(p_.cd_weight);
    ++w.cd_updates;
    n.t = t;
    n.valid = 1;
    if (v >= std::uint32_t(p_.cd_threshold)) {
      n.v = 0;
      n.fired = 1;
      ++w.cd_spikes;
      coincidence(x, e.y, d, t, w, out);
    } else {
      n.v = static_cast<std::uint16_t>(std::min(v, max_v_));
      n.fired = 0;
    }
  }
  counters_.add(w);
  return w;
}

void SpikingStereo::coincidence(int x, int y, int d, std::uint32_t t, EventWork& w,
                                std::vector<aer::DisparityEvent>& out) {
  const int r = p_.radius;
  for (int b = -r; b <= r; ++b) {
    const int yy = y + b;
    if (yy < 0 || yy >= p_.height) continue;
    for (int a = -r; a <= r; ++a) dd_input(x + a, yy, d, p_.w_exc, t, w, out);
    for (int k = -r; k <= r; ++k)
      if (k != 0) dd_input(x + k, yy, d + 2 * k, -p_.w_inh, t, w, out);
  }
}

void SpikingStereo::dd_input(int x, int y, int d, int delta, std::uint32_t t, EventWork& w,
                             std::vector<aer::DisparityEvent>& out) {
  if (!inside(x, y, d)) return;
  Neuron& n = dd_[dd_index(y, x, d)];
  const std::int64_t v = std::int64_t(decayed(n, decay_d_, t)) + delta;
  ++w.dd_updates;
  n.t = t;
  n.valid = 1;
  if (v >= p_.dd_threshold) {
    n.v = 0;
    n.fired = 1;
    dd_spike(x, y, d, t, w, out);
    return;
  }
  n.v = static_cast<std::uint16_t>(std::clamp<std::int64_t>(v, 0, max_v_));
  n.fired = 0;
}

void SpikingStereo::inhibit(int x, int y, int d, std::uint32_t t, EventWork& w) {
  Neuron& n = dd_[dd_index(y, x, d)];
  const std::int64_t v = std::int64_t(decayed(n, decay_d_, t)) - p_.w_rec;
  n.v = static_cast<std::uint16_t>(std::max<std::int64_t>(v, 0));
  n.t = t;
  n.valid = 1;
  n.fired = 0;
  ++w.dd_inhibited;
}

void SpikingStereo::dd_spike(int x, int y, int d, std::uint32_t t, EventWork& w,
                             std::vector<aer::DisparityEvent>& out) {
  ++w.dd_spikes;
  const int x_right = x - d;
  for (int d2 = 0; d2 <= p_.max_disparity; ++d2) {
    if (d2 == d) continue;
    if (x - d2 >= 0) inhibit(x, y, d2, t, w);                              // left line of sight
    if (x_right + d2 < p_.width) inhibit(x_right + d2, y, d2, t, w);      // right line of sight
  }
  // The coincidence at the DD's own place that makes its spike an output.
  int polarity = -1;
  std::uint32_t latest = 0;
  for (int p = 1; p >= 0; --p) {
    const Neuron& c = cd_[cd_index(p, y, x, d)];
    if (!c.valid || !c.fired || std::uint64_t(t - c.t) > filter_us_) continue;
    if (polarity < 0 || c.t > latest) polarity = p, latest = c.t;
  }
  if (polarity < 0) return;
  ++w.outputs;
  out.push_back({t, static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::uint8_t>(d),
                 static_cast<std::uint8_t>(polarity)});
}

std::vector<aer::DisparityEvent> run_spiking_stereo(const SpikingStereoParams& p, std::vector<aer::Event> events,
                                                    SpikingStereoCounters* counters) {
  aer::sort_events(events);
  SpikingStereo net(p);
  std::vector<aer::DisparityEvent> out;
  for (const aer::Event& e : events) net.process(e, out);
  if (counters) *counters = net.counters();
  return out;
}

}  // namespace stereovp::kernels
