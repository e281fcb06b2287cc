// The cooperative spiking stereo network against the seed's equations worked
// by hand: the LIF decay, the CD temporal sensitivity S, the DD threshold in
// time, mutual inhibition along a line of sight, the C- plane, the output filter.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "models/kernels/spiking_stereo.h"

namespace stereovp::kernels {
namespace {

using aer::Eye;

aer::Event ev(std::uint64_t t, int x, int y, int p, Eye eye) {
  return {t, std::uint16_t(x), std::uint16_t(y), std::uint8_t(p), eye, aer::kUnknownDisparity};
}

SpikingStereoParams small() {
  SpikingStereoParams p;
  p.width = 32;
  p.height = 8;
  p.max_disparity = 6;
  p.tau_c_ps = 10'000'000;  // 10 us
  p.cd_weight = 256;
  p.cd_threshold = 320;     // S = 10 ln 4 = 13.86 us
  p.tau_d_ps = 20'000'000'000;
  p.radius = 0;
  return p;
}

TEST(Decay, FollowsTheExponentialWithinRounding) {
  const double tau_us = 37.5;
  const Decay decay(37'500'000, 65535);
  for (std::uint64_t dt : {0u, 1u, 10u, 100u, 1023u, 1024u, 1500u, 3000u})
    for (std::uint32_t v : {1u, 255u, 1000u, 65535u}) {
      const double expect = v * std::exp(-double(dt) / tau_us);
      // one rounding per multiply: the table lookup and one per set bit of dt >> 10
      EXPECT_NEAR(double(decay.apply(v, dt)), expect, 2.0) << "v " << v << " dt " << dt;
    }
  // 65535 e^{-h/tau} < 1/2 from h = tau ln(131072) = 441.2 us on
  EXPECT_EQ(decay.horizon(), std::uint64_t(std::ceil(tau_us * std::log(2.0 * 65535 + 2))));
  EXPECT_EQ(decay.apply(65535, decay.horizon()), 0u);
}

TEST(SpikingStereo, SensitivityIsTheSeedsFormula) {
  SpikingStereoParams p = small();
  EXPECT_NEAR(p.sensitivity_us(), 10.0 * std::log(4.0), 1e-9);
  p.cd_threshold = 384;  // theta / w = 1.5: S = tau ln 2
  EXPECT_NEAR(p.sensitivity_us(), 10.0 * std::log(2.0), 1e-9);
}

// Left x = 10 and right x = 7 on one row are the CD (10, y, 3); S = 13.86 us.
int coincidences(std::uint64_t dt) {
  SpikingStereo net(small());
  std::vector<aer::DisparityEvent> out;
  int spikes = int(net.process(ev(100, 10, 2, 1, Eye::left), out).cd_spikes);
  EXPECT_EQ(spikes, 0) << "one input spike never fires a CD";
  const EventWork w = net.process(ev(100 + dt, 7, 2, 1, Eye::right), out);
  if (w.cd_spikes) {
    EXPECT_EQ(net.cd_potential(1, 10, 2, 3, 100 + dt), 0u) << "the CD that fired is (10, 2, 3), reset";
  }
  return spikes + int(w.cd_spikes);
}

TEST(SpikingStereo, CoincidenceFiresWithinTheSensitivityOnly) {
  EXPECT_EQ(coincidences(0), 1);
  EXPECT_EQ(coincidences(13), 1);  // S - 0.86 us
  EXPECT_EQ(coincidences(15), 0);  // S + 1.14 us
  EXPECT_EQ(coincidences(40), 0);
}

TEST(SpikingStereo, OppositePolaritiesDoNotCoincide) {
  SpikingStereo net(small());
  std::vector<aer::DisparityEvent> out;
  net.process(ev(100, 10, 2, 1, Eye::left), out);
  EXPECT_EQ(net.process(ev(101, 7, 2, 0, Eye::right), out).cd_spikes, 0u);
}

TEST(SpikingStereo, OneEventUpdatesOneCdPerDisparityInsideTheSensor) {
  SpikingStereo net(small());
  std::vector<aer::DisparityEvent> out;
  EXPECT_EQ(net.process(ev(0, 10, 0, 1, Eye::left), out).cd_updates, 7u);   // d = 0..6
  EXPECT_EQ(net.process(ev(0, 2, 1, 1, Eye::left), out).cd_updates, 3u);    // x - d >= 0: d = 0..2
  EXPECT_EQ(net.process(ev(0, 28, 1, 1, Eye::right), out).cd_updates, 4u);  // x_R + d < 32: d = 0..3
  EXPECT_EQ(net.process(ev(0, 40, 1, 1, Eye::left), out).cd_updates, 0u);   // outside: dropped
  EXPECT_EQ(net.counters().dropped, 1u);
}

// Coincidences at (10, 2, 3) at t0 and t0 + dt: theta_d = 500 with w_exc = 256
// fires when 256 e^{-dt/tau_d} + 256 >= 500, dt <= 20 ms ln(256/244) = 960 us.
std::vector<aer::DisparityEvent> two_coincidences(SpikingStereoParams p, std::uint64_t dt) {
  p.dd_threshold = 500;
  SpikingStereo net(p);
  std::vector<aer::DisparityEvent> out;
  for (std::uint64_t t : {std::uint64_t{1000}, 1000 + dt}) {
    net.process(ev(t, 10, 2, 0, Eye::left), out);
    net.process(ev(t, 7, 2, 0, Eye::right), out);
  }
  return out;
}

TEST(SpikingStereo, DisparityDetectorIntegratesWithinItsTimeConstant) {
  const std::vector<aer::DisparityEvent> fired = two_coincidences(small(), 900);
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], (aer::DisparityEvent{1900, 10, 2, 3, 0}));
  EXPECT_TRUE(two_coincidences(small(), 1100).empty());
}

TEST(SpikingStereo, MutualInhibitionResetsTheLineOfSight) {
  // DD (10, 2, 1) gets one coincidence first, then DD (10, 2, 3) on the same
  // left line of sight fires; a second coincidence at d = 1 then fires (10, 2, 1)
  // only when the spike did not reset it (w_rec = 0).
  for (int w_rec : {0, 1024}) {
    SpikingStereoParams p = small();
    p.dd_threshold = 500;
    p.w_rec = w_rec;
    SpikingStereo net(p);
    std::vector<aer::DisparityEvent> out;
    net.process(ev(1000, 10, 2, 1, Eye::left), out);
    net.process(ev(1000, 9, 2, 1, Eye::right), out);  // d = 1
    EXPECT_EQ(net.dd_potential(10, 2, 1, 1000), 256u);
    for (std::uint64_t t : {std::uint64_t{1100}, std::uint64_t{1200}}) {
      net.process(ev(t, 10, 2, 0, Eye::left), out);
      net.process(ev(t, 7, 2, 0, Eye::right), out);  // d = 3
    }
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].d, 3);
    EXPECT_EQ(net.dd_potential(10, 2, 1, 1200), w_rec ? 0u : 253u) << "256 e^{-200 us / 20 ms} = 253.45";
    // The right line of sight of (10, 2, 3) is x_R = 7: (11, 2, 4) was reset as well.
    EXPECT_EQ(net.counters().dd_inhibited, 2u * 6u) << "6 other disparities on each of the two lines";
    net.process(ev(1300, 10, 2, 1, Eye::left), out);
    net.process(ev(1300, 9, 2, 1, Eye::right), out);
    EXPECT_EQ(out.size(), w_rec ? 1u : 2u);
  }
}

TEST(SpikingStereo, CoincidenceInhibitsItsCyclopeanPlane) {
  // radius 1: a CD spike at (10, 2, 3) excites (9..11, 1..3, 3) and inhibits
  // (10 + k, 1..3, 3 + 2k) for k = +-1: (9, ., 1) and (11, ., 5), all of the
  // same cyclopean position 2x - d = 17.
  SpikingStereoParams p = small();
  p.radius = 1;
  p.w_exc = 100;
  p.w_inh = 60;
  SpikingStereo net(p);
  std::vector<aer::DisparityEvent> out;
  // Charge the two inhibited DDs first through their own coincidences.
  net.process(ev(0, 9, 1, 1, Eye::left), out);
  net.process(ev(0, 8, 1, 1, Eye::right), out);  // (9, 1, 1)
  net.process(ev(0, 11, 3, 1, Eye::left), out);
  net.process(ev(0, 6, 3, 1, Eye::right), out);  // (11, 3, 5)
  EXPECT_EQ(net.dd_potential(9, 1, 1, 0), 100u);
  EXPECT_EQ(net.dd_potential(11, 3, 5, 0), 100u);
  net.process(ev(0, 10, 2, 0, Eye::left), out);
  const EventWork w = net.process(ev(0, 7, 2, 0, Eye::right), out);
  EXPECT_EQ(w.cd_spikes, 1u);
  EXPECT_EQ(w.dd_updates, 9u + 6u);
  EXPECT_EQ(net.dd_potential(9, 1, 1, 0), 40u);
  EXPECT_EQ(net.dd_potential(11, 3, 5, 0), 40u);
  EXPECT_EQ(net.dd_potential(11, 3, 3, 0), 100u);
  EXPECT_EQ(net.dd_potential(10, 2, 3, 0), 100u);
}

TEST(SpikingStereo, OutputNeedsTheOwnCoincidenceWithinTheFilterWindow) {
  // radius 1, theta_d = 500 < 256 (1 + e^{-50 us / 20 ms}): the own CD at (10, 2, 3) fires at t = 0, the
  // neighbour (11, 2, 3) at t = 50 us fires the DD (10, 2, 3): an output only
  // when the filter window reaches back 50 us.
  for (std::int64_t window_us : {0, 49, 50}) {
    SpikingStereoParams p = small();
    p.radius = 1;
    p.dd_threshold = 500;
    p.w_inh = 0;
    p.filter_window_ps = window_us * 1'000'000;
    SpikingStereo net(p);
    std::vector<aer::DisparityEvent> out;
    net.process(ev(0, 10, 2, 1, Eye::left), out);
    net.process(ev(0, 7, 2, 1, Eye::right), out);
    net.process(ev(50, 11, 2, 0, Eye::left), out);
    net.process(ev(50, 8, 2, 0, Eye::right), out);
    // DDs (10..12, 1..3, 3) got the second spike; (10, ., 3) and (11, ., 3) had the first.
    std::vector<aer::DisparityEvent> at_10;
    for (const auto& e : out)
      if (e.x == 10 && e.y == 2) at_10.push_back(e);
    if (window_us >= 50) {
      ASSERT_EQ(at_10.size(), 1u) << "window " << window_us;
      EXPECT_EQ(at_10[0], (aer::DisparityEvent{50, 10, 2, 3, 1})) << "the polarity of the own CD's spike";
    } else {
      EXPECT_TRUE(at_10.empty()) << "window " << window_us;
    }
  }
}

TEST(SpikingStereo, RejectsParametersOutsideTheModel) {
  SpikingStereoParams p = small();
  p.cd_threshold = 2 * p.cd_weight + 1;  // two spikes could not fire it
  EXPECT_THROW(SpikingStereo{p}, std::invalid_argument);
  p = small();
  p.cd_threshold = p.cd_weight;  // one spike would
  EXPECT_THROW(SpikingStereo{p}, std::invalid_argument);
  p = small();
  p.max_disparity = 300;
  EXPECT_THROW(SpikingStereo{p}, std::invalid_argument);
}

TEST(SpikingStereo, MemoryCountsOnlyNeuronsInsideTheSensor) {
  SpikingStereo net(small());
  // DDs: sum over d = 0..6 of (32 - d) * 8 = (32 * 7 - 21) * 8
  EXPECT_EQ(net.dd_neurons(), std::uint64_t((32 * 7 - 21) * 8));
  EXPECT_EQ(net.cd_neurons(), 2 * net.dd_neurons());
  EXPECT_EQ(net.neuron_bits(), 16 + 32 + 2);
}

}  // namespace
}  // namespace stereovp::kernels
