// The DVS event sources against analysis: the contrast-threshold model on a
// known log ramp, the AER read-out, the RDS flip rate p x pixels x updates and
// its geometry (every left event with ground truth has its right partner at
// x - d), the saccade path, and determinism.
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "models/kernels/stereo_dvs.h"

namespace stereovp::kernels {
namespace {

using aer::Eye;

TEST(ContrastCrossings, OneEventPerThresholdStepAtTheInterpolatedTime) {
  // ln I rises linearly 0 -> 1 over 1000 us; C = 0.15: levels 0.15 .. 0.90.
  DvsPixel px;
  std::vector<std::pair<double, int>> out;
  contrast_crossings(px, 0.0, 1.0, 0.0, 1000.0, 0.15, 0.0, out);
  ASSERT_EQ(out.size(), 6u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(out[i].first, 150.0 * double(i + 1), 1e-6);
    EXPECT_EQ(out[i].second, 1);
  }
  EXPECT_NEAR(px.reference, 0.90, 1e-12);
  // Back down to 0.5 over the next 1000 us: levels 0.75, 0.60 (0.45 not reached).
  out.clear();
  contrast_crossings(px, 1.0, 0.5, 1000.0, 2000.0, 0.15, 0.0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].first, 1000.0 + 1000.0 * 0.25 / 0.5, 1e-6);
  EXPECT_NEAR(out[1].first, 1000.0 + 1000.0 * 0.40 / 0.5, 1e-6);
  EXPECT_EQ(out[0].second, 0);
}

TEST(ContrastCrossings, RefractoryPeriodLosesEventsButNotTheLevel) {
  // The same ramp, refractory 200 us: 150 fires, 300 lost (150 us later),
  // 450 fires, 600 lost, 750 fires, 900 lost.
  DvsPixel px;
  std::vector<std::pair<double, int>> out;
  contrast_crossings(px, 0.0, 1.0, 0.0, 1000.0, 0.15, 200.0, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0].first, 150.0, 1e-6);
  EXPECT_NEAR(out[1].first, 450.0, 1e-6);
  EXPECT_NEAR(out[2].first, 750.0, 1e-6);
  EXPECT_NEAR(px.reference, 0.90, 1e-12);
}

TEST(ReadOut, SerialisesEventsAtTheBusRate) {
  std::vector<aer::Event> ev(4);
  read_out(ev, {10.0, 10.0, 10.0, 50.5}, 500000);  // 2 us per event
  EXPECT_EQ(ev[0].t_us, 10u);
  EXPECT_EQ(ev[1].t_us, 12u);
  EXPECT_EQ(ev[2].t_us, 14u);
  EXPECT_EQ(ev[3].t_us, 50u);  // the bus is free again: its own time, in whole us
}

RdsParams small_rds() {
  RdsParams p;
  p.width = 100;
  p.height = 80;
  p.duration_ps = 500'000'000'000;  // 0.5 s: updates at 10, 20, ..., 490 ms
  return p;
}

TEST(Rds, FlipRateIsProbabilityTimesPixelsTimesUpdates) {
  const RdsParams p = small_rds();
  const std::vector<aer::Event> ev = rds_events(p);
  std::int64_t left = 0, right = 0;
  for (const aer::Event& e : ev) (e.eye == Eye::left ? left : right) += 1;
  const double n = 49.0 * p.width * p.height, mean = n * p.flip_probability;
  const double sd = std::sqrt(n * p.flip_probability * (1 - p.flip_probability));
  EXPECT_NEAR(double(left), mean, 5 * sd);
  EXPECT_NEAR(double(right), mean, 5 * sd);
  // 100 Hz: the first update at 10 ms, the last read out before 0.5 s.
  EXPECT_GE(ev.front().t_us, 10000u);
  EXPECT_LT(ev.back().t_us, 500000u);
}

TEST(Rds, EveryLeftEventWithGroundTruthHasItsRightPartner) {
  RdsParams p = small_rds();
  p.duration_ps = 50'000'000'000;
  const Image8 disp = rds_disparity(p);
  const std::vector<aer::Event> ev = rds_events(p);
  // (update, y, x) -> polarity and time of the right events
  std::map<std::tuple<std::uint64_t, int, int>, aer::Event> right;
  for (const aer::Event& e : ev)
    if (e.eye == Eye::right) right[{e.t_us / 10000, e.y, e.x}] = e;
  std::int64_t with_gt = 0, left = 0;
  for (const aer::Event& e : ev) {
    if (e.eye != Eye::left) continue;
    ++left;
    if (e.gt == aer::kUnknownDisparity) continue;
    ++with_gt;
    ASSERT_EQ(e.gt, disp.at(e.x, e.y));
    const auto it = right.find({e.t_us / 10000, e.y, e.x - e.gt});
    ASSERT_NE(it, right.end()) << "left (" << e.x << ", " << e.y << ") d " << int(e.gt);
    EXPECT_EQ(it->second.polarity, e.polarity);
    EXPECT_LE(std::llabs(std::int64_t(it->second.t_us) - std::int64_t(e.t_us)), 10) << "read out nearly together";
  }
  EXPECT_GT(with_gt, left * 3 / 4) << "occluded and border pixels are a small part";
}

TEST(Rds, CubeDisparitiesLieBetweenFarAndNear) {
  const RdsParams p = small_rds();
  const Image8 disp = rds_disparity(p);
  int background = 0, lo = 255, hi = 0;
  for (std::uint8_t v : disp.pixels) {
    if (v == p.background) {
      ++background;
      continue;
    }
    lo = std::min<int>(lo, v);
    hi = std::max<int>(hi, v);
  }
  EXPECT_EQ(lo, p.cube_far);
  EXPECT_EQ(hi, p.cube_near);
  EXPECT_GT(background, int(disp.pixels.size()) / 2) << "a wireframe, not a solid";
}

TEST(Rds, DeterministicFromTheSeed) {
  RdsParams p = small_rds();
  p.duration_ps = 30'000'000'000;
  const auto a = rds_events(p), b = rds_events(p);
  EXPECT_EQ(a, b);
  p.seed = 2;
  EXPECT_NE(a, rds_events(p));
}

TEST(Saccade, OffsetFollowsTheTriangle) {
  SaccadeParams p;
  p.saccade_amplitude = 4;
  p.saccade_ps = 10'000'000'000;  // 10 ms a side
  double x, y;
  saccade_offset(p, 0, x, y);
  EXPECT_DOUBLE_EQ(x, 0);
  EXPECT_DOUBLE_EQ(y, 0);
  saccade_offset(p, 5000, x, y);
  EXPECT_DOUBLE_EQ(x, 2);
  EXPECT_DOUBLE_EQ(y, 0);
  saccade_offset(p, 20000, x, y);  // the apex
  EXPECT_NEAR(x, 2, 1e-12);
  EXPECT_NEAR(y, 2 * std::sqrt(3.0), 1e-12);
  saccade_offset(p, 30000, x, y);  // back at the start
  EXPECT_NEAR(x, 0, 1e-12);
  EXPECT_NEAR(y, 0, 1e-12);
}

TEST(Saccade, AStepEdgeFiresOnlyWhereItMovesWithItsPolarity) {
  // A vertical step dark | bright (x < 10: 20, else 200) moved right by up
  // to 3 px: pixels 10..12 darken (13 ends exactly on the old edge, still 200) (OFF events), columns far from the edge stay silent.
  Image8 img(24, 4, 20), gt(24, 4, 7);
  for (int y = 0; y < 4; ++y)
    for (int x = 10; x < 24; ++x) img.at(x, y) = 200;
  SaccadeParams p;
  p.duration_ps = 10'000'000'000;  // the first leg only: x offset 0 -> 3 (y stays 0)
  p.saccade_ps = 10'000'000'000;
  const std::vector<aer::Event> ev = saccade_events(p, img, img, gt);
  ASSERT_FALSE(ev.empty());
  for (const aer::Event& e : ev) {
    EXPECT_GE(e.x, 10);
    EXPECT_LE(e.x, 12);
    EXPECT_EQ(e.polarity, 0) << "the bright side moves away: darker";
    if (e.eye == Eye::left) {
      EXPECT_EQ(e.gt, 7);
    }
  }
  // Full swing ln(208 / 28) = 2.005 at pixels 10..12: 13 events of C = 0.15 each
  // when nothing is refractory (100 us refractory, 2.3 ms between steps).
  int at_11 = 0;
  for (const aer::Event& e : ev) at_11 += e.eye == Eye::left && e.x == 11 && e.y == 0;
  EXPECT_EQ(at_11, int(std::floor(std::log(208.0 / 28.0) / 0.15)));
}

TEST(Saccade, GroundTruthIsUnknownWhereTheRightImageFallsOffTheSensor) {
  // The same edge with a GT of 11: left pixels 10 (10 - 11 < 0) have no right
  // partner on the sensor; 11 and 12 do.
  Image8 img(24, 4, 20), gt(24, 4, 11);
  for (int y = 0; y < 4; ++y)
    for (int x = 10; x < 24; ++x) img.at(x, y) = 200;
  SaccadeParams p;
  p.duration_ps = p.saccade_ps = 10'000'000'000;
  int known = 0, unknown = 0;
  for (const aer::Event& e : saccade_events(p, img, img, gt)) {
    if (e.eye != Eye::left) continue;
    if (e.x < 11) {
      EXPECT_EQ(e.gt, aer::kUnknownDisparity);
      ++unknown;
    } else {
      EXPECT_EQ(e.gt, 11);
      ++known;
    }
  }
  EXPECT_GT(known, 0);
  EXPECT_GT(unknown, 0);
}

TEST(ResizeArea, MeansTheCoveredPixels) {
  Image8 in(4, 2);
  const std::uint8_t v[] = {0, 10, 20, 30, 40, 50, 60, 70};
  std::copy(v, v + 8, in.pixels.begin());
  const Image8 out = resize_area(in, 2, 1);
  EXPECT_EQ(out.at(0, 0), 25);  // (0 + 10 + 40 + 50) / 4
  EXPECT_EQ(out.at(1, 0), 45);
}

TEST(ResizeGroundTruth, ScalesDisparitiesAndKeepsUnknown) {
  Image8 gt(4, 2, 100);
  gt.at(1, 1) = 0;
  const Image8 out = resize_ground_truth(gt, 2, 1);
  EXPECT_EQ(out.at(0, 0), 0) << "the nearest sample of output (0, 0) is input (1, 1): unknown";
  EXPECT_EQ(out.at(1, 0), 50) << "input (3, 1), halved with the width";
}

}  // namespace
}  // namespace stereovp::kernels
