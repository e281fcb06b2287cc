#include "tools/event_sad.h"

#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace stereovp::eval {

namespace aer = kernels::aer;

namespace {

/// One sensor's last event per pixel.
struct Surface {
  int width, height;
  std::vector<std::uint64_t> t;
  std::vector<std::int8_t> sign;  // 0: never fired
  Surface(int w, int h) : width(w), height(h), t(std::size_t(w) * h), sign(std::size_t(w) * h) {}
  void add(const aer::Event& e) {
    const std::size_t i = std::size_t(e.y) * width + e.x;
    t[i] = e.t_us;
    sign[i] = e.polarity ? 1 : -1;
  }
  int at(int x, int y, std::uint64_t since) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0;
    const std::size_t i = std::size_t(y) * width + x;
    return sign[i] && t[i] >= since ? sign[i] : 0;
  }
};

}  // namespace

void EventSadParams::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("event SAD: " + what);
  };
  require(width >= 1 && height >= 1 && width <= aer::kMaxSensorSize && height <= aer::kMaxSensorSize,
          "sensor size outside 1..2048");
  require(max_disparity >= 0 && max_disparity <= 255, "max_disparity must be 0..255");
  require(radius >= 0 && radius <= 16, "radius must be 0..16");
  require(window_ps >= 0 && lag_ps >= 0, "window and lag must not be negative");
}

std::vector<aer::DisparityEvent> run_event_sad(const EventSadParams& p, std::vector<aer::Event> events) {
  p.validate();
  aer::sort_events(events);
  Surface left(p.width, p.height), right(p.width, p.height);
  const std::uint64_t window = std::uint64_t(p.window_ps / 1000000), lag = std::uint64_t(p.lag_ps / 1000000);
  std::vector<aer::DisparityEvent> out;
  std::size_t seen = 0;
  for (const aer::Event& e : events) {
    if (e.eye != aer::Eye::left || e.x >= p.width || e.y >= p.height) continue;
    for (; seen < events.size() && events[seen].t_us <= e.t_us + lag; ++seen) {
      const aer::Event& s = events[seen];
      if (s.x < p.width && s.y < p.height) (s.eye == aer::Eye::left ? left : right).add(s);
    }
    const std::uint64_t since = e.t_us > window ? e.t_us - window : 0;
    int best_d = 0, best = std::numeric_limits<int>::max();
    for (int d = 0; d <= p.max_disparity; ++d) {
      int sad = 0;
      for (int j = -p.radius; j <= p.radius; ++j)
        for (int i = -p.radius; i <= p.radius; ++i)
          sad += std::abs(left.at(e.x + i, e.y + j, since) - right.at(e.x + i - d, e.y + j, since));
      if (sad < best) best = sad, best_d = d;
    }
    out.push_back({e.t_us, e.x, e.y, std::uint8_t(best_d), e.polarity});
  }
  return out;
}

}  // namespace stereovp::eval
