// The event-SAD baseline on a hand-made pair: a random signed dot pattern in
// the left sensor, the same shifted left by 3 in the right; the minimum SAD
// is then 0 at d = 3 alone wherever the window sees enough dots.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tools/event_sad.h"

namespace stereovp::eval {
namespace {

namespace aer = kernels::aer;

TEST(EventSad, FindsTheShiftOfARandomPattern) {
  EventSadParams p;
  p.width = 40;
  p.height = 10;
  p.max_disparity = 8;
  p.window_ps = p.lag_ps = 100'000'000;
  std::mt19937 rng(3);
  std::vector<aer::Event> ev;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (rng() % 3 == 0) {
        const std::uint8_t pol = rng() % 2;
        ev.push_back({50, std::uint16_t(x), std::uint16_t(y), pol, aer::Eye::left, aer::kUnknownDisparity});
        if (x >= 3) ev.push_back({52, std::uint16_t(x - 3), std::uint16_t(y), pol, aer::Eye::right, aer::kUnknownDisparity});
      }
  const std::vector<aer::DisparityEvent> out = run_event_sad(p, ev);
  std::size_t left = 0, inner = 0, at3 = 0;
  for (const aer::Event& e : ev) left += e.eye == aer::Eye::left;
  ASSERT_EQ(out.size(), left) << "one disparity event per left event";
  for (const aer::DisparityEvent& e : out) {
    if (e.x < 3 + 8 + 2 || e.y < 2 || e.y >= p.height - 2 || e.x >= p.width - 2) continue;  // full windows only
    ++inner;
    at3 += e.d == 3;
  }
  EXPECT_GT(inner, 30u) << "a third of the 150 full-window pixels";
  EXPECT_EQ(at3, inner);
}

TEST(EventSad, EventsOutsideTheWindowAreForgotten) {
  // The right partner arrives 200 us after a 100 us window closed: nothing to
  // match, every d costs the same, the smallest (0) wins.
  EventSadParams p;
  p.width = 8;
  p.height = 1;
  p.max_disparity = 4;
  p.radius = 0;
  p.window_ps = p.lag_ps = 100'000'000;
  const std::vector<aer::Event> ev = {{0, 6, 0, 1, aer::Eye::right, 255}, {300, 6, 0, 1, aer::Eye::left, 255},
                                      {300, 4, 0, 1, aer::Eye::right, 255}};
  const std::vector<aer::DisparityEvent> out = run_event_sad(p, ev);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].d, 2) << "the recent right event at x = 4";
  EventSadParams bad = p;
  bad.radius = -1;
  EXPECT_THROW(run_event_sad(bad, ev), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::eval
