#include "models/kernels/stereo_dvs.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace stereovp::kernels {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("stereo DVS: " + what);
}

/// Uniform in [0, 1) from the generator's bits alone (std's distributions
/// differ between library versions; this does not).
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

struct Timed {
  double t_us;
  aer::Event e;
};

std::vector<aer::Event> finish(std::vector<Timed>& left, std::vector<Timed>& right, std::uint64_t rate) {
  std::vector<aer::Event> all;
  for (auto* side : {&left, &right}) {
    std::stable_sort(side->begin(), side->end(), [](const Timed& a, const Timed& b) { return a.t_us < b.t_us; });
    std::vector<aer::Event> events;
    std::vector<double> times;
    events.reserve(side->size());
    times.reserve(side->size());
    for (const Timed& t : *side) {
      events.push_back(t.e);
      times.push_back(t.t_us);
    }
    read_out(events, times, rate);
    all.insert(all.end(), events.begin(), events.end());
  }
  aer::sort_events(all);
  return all;
}

// ---- the wireframe cube ----------------------------------------------------

struct Vec3 {
  double x, y, z;
};

Vec3 rotate(Vec3 v, double yaw, double pitch) {
  const Vec3 a{v.x * std::cos(yaw) + v.z * std::sin(yaw), v.y, -v.x * std::sin(yaw) + v.z * std::cos(yaw)};
  return {a.x, a.y * std::cos(pitch) - a.z * std::sin(pitch), a.y * std::sin(pitch) + a.z * std::cos(pitch)};
}

}  // namespace

void contrast_crossings(DvsPixel& px, double a, double b, double t0, double t1, double c, double refractory_us,
                        std::vector<std::pair<double, int>>& out) {
  while (std::abs(b - px.reference) >= c) {
    const int polarity = b > px.reference ? 1 : 0;
    px.reference += polarity ? c : -c;
    const double t = t0 + (t1 - t0) * (px.reference - a) / (b - a);
    if (t - px.last_event_us < refractory_us) continue;  // the pixel is still in reset: the event is lost
    px.last_event_us = t;
    out.emplace_back(t, polarity);
  }
}

void read_out(std::vector<aer::Event>& events, const std::vector<double>& times_us, std::uint64_t rate) {
  require(rate > 0, "readout_rate must be positive");
  require(events.size() == times_us.size(), "one time per event");
  const double step = 1e6 / double(rate);
  double bus_free = -1e300;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const double t = std::max(times_us[i], bus_free);
    bus_free = t + step;
    events[i].t_us = static_cast<std::uint64_t>(std::floor(t));
  }
}

Image8 rds_disparity(const RdsParams& p) {
  require(p.cube_far <= p.cube_near && p.background >= 0 && p.cube_near <= 254, "RDS disparities must be 0..254 with far <= near");
  Image8 disp(p.width, p.height, static_cast<std::uint8_t>(p.background));
  const double yaw = 35.0 * kPi / 180.0, pitch = 25.0 * kPi / 180.0;
  const double scale = 0.28 * std::min(p.width, p.height);
  const double cx = 0.5 * p.width, cy = 0.5 * p.height;
  const int half = std::max(1, std::min(p.width, p.height) / 100);  // edge half-thickness
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back(rotate({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0}, yaw, pitch));
  double zmin = v[0].z, zmax = v[0].z;
  for (const Vec3& a : v) zmin = std::min(zmin, a.z), zmax = std::max(zmax, a.z);
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      const Vec3 a = v[i], b = v[i | bit];  // an edge: the vertices differ in one coordinate
      const double len = scale * std::hypot(b.x - a.x, b.y - a.y);
      const int steps = std::max(1, int(std::ceil(len * 4)));
      for (int s = 0; s <= steps; ++s) {
        const double f = double(s) / steps;
        const double px = cx + scale * (a.x + f * (b.x - a.x)), py = cy + scale * (a.y + f * (b.y - a.y));
        const double z = a.z + f * (b.z - a.z);
        const int d = int(std::lround(p.cube_far + (p.cube_near - p.cube_far) * (z - zmin) / (zmax - zmin)));
        for (int yy = int(std::lround(py)) - half; yy <= int(std::lround(py)) + half; ++yy)
          for (int xx = int(std::lround(px)) - half; xx <= int(std::lround(px)) + half; ++xx)
            if (xx >= 0 && yy >= 0 && xx < p.width && yy < p.height && d > disp.at(xx, yy))
              disp.at(xx, yy) = static_cast<std::uint8_t>(d);
      }
    }
  }
  return disp;
}

std::vector<aer::Event> rds_events(const RdsParams& p) {
  require(p.width >= 1 && p.height >= 1 && p.width <= aer::kMaxSensorSize && p.height <= aer::kMaxSensorSize,
          "sensor size outside 1..2048");
  require(p.update_hz > 0 && p.flip_probability >= 0 && p.flip_probability <= 1, "bad RDS update rate or flip probability");
  const Image8 disp = rds_disparity(p);
  const int w = p.width, h = p.height;
  // Which left pixel each right pixel shows (-1: none, it has dots of its own).
  std::vector<int> source(std::size_t(w) * h, -1);
  std::vector<int> shown_d(std::size_t(w) * h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = disp.at(x, y), xr = x - d;
      const std::size_t r = std::size_t(y) * w + xr;
      if (xr >= 0 && d > shown_d[r]) shown_d[r] = d, source[r] = x;
    }
  std::mt19937_64 rng(p.seed);
  std::vector<std::uint8_t> left(std::size_t(w) * h), right_own(std::size_t(w) * h);
  for (auto& v : left) v = uniform(rng) < 0.5;
  for (auto& v : right_own) v = uniform(rng) < 0.5;
  std::vector<Timed> ev_left, ev_right;
  std::vector<std::uint8_t> flipped(left.size());
  const double period_us = 1e6 / double(p.update_hz), end_us = double(p.duration_ps) / 1e6;
  for (std::uint64_t k = 1; double(k) * period_us < end_us; ++k) {
    const double t = double(k) * period_us;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        flipped[i] = uniform(rng) < p.flip_probability;
        if (!flipped[i]) continue;
        left[i] ^= 1;
        const int d = disp.at(x, y);
        const bool visible = x - d >= 0 && source[i - d] == x;
        aer::Event e{0, std::uint16_t(x), std::uint16_t(y), left[i], aer::Eye::left,
                     visible ? std::uint8_t(d) : aer::kUnknownDisparity};
        ev_left.push_back({t, e});
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        bool flip;
        if (source[i] >= 0) {
          flip = flipped[std::size_t(y) * w + source[i]];
        } else {
          flip = uniform(rng) < p.flip_probability;
          if (flip) right_own[i] ^= 1;
        }
        if (!flip) continue;
        const std::uint8_t value = source[i] >= 0 ? left[std::size_t(y) * w + source[i]] : right_own[i];
        ev_right.push_back({t, {0, std::uint16_t(x), std::uint16_t(y), value, aer::Eye::right, aer::kUnknownDisparity}});
      }
  }
  return finish(ev_left, ev_right, p.readout_rate);
}

// ---- images moved by saccades ---------------------------------------------

Image8 resize_area(const Image8& in, int w, int h) {
  require(w >= 1 && h >= 1 && !in.empty(), "resize to an empty image");
  Image8 out(w, h);
  const double sx = double(in.width) / w, sy = double(in.height) / h;
  for (int y = 0; y < h; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < w; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double sum = 0, area = 0;
      for (int yy = int(std::floor(y0)); yy < int(std::ceil(y1)) && yy < in.height; ++yy) {
        const double fy = std::min(y1, yy + 1.0) - std::max(y0, double(yy));
        for (int xx = int(std::floor(x0)); xx < int(std::ceil(x1)) && xx < in.width; ++xx) {
          const double f = fy * (std::min(x1, xx + 1.0) - std::max(x0, double(xx)));
          sum += f * in.at(xx, yy);
          area += f;
        }
      }
      out.at(x, y) = static_cast<std::uint8_t>(std::lround(sum / area));
    }
  }
  return out;
}

Image8 resize_ground_truth(const Image8& gt, int w, int h) {
  require(w >= 1 && h >= 1 && !gt.empty(), "resize to an empty image");
  Image8 out(w, h);
  const double s = double(w) / gt.width;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(gt.width - 1, int((x + 0.5) * gt.width / w));
      const int sy = std::min(gt.height - 1, int((y + 0.5) * gt.height / h));
      const int v = gt.at(sx, sy);
      out.at(x, y) = static_cast<std::uint8_t>(v ? std::max(1L, std::lround(v * s)) : 0);
    }
  return out;
}

void saccade_offset(const SaccadeParams& p, double t_us, double& ox, double& oy) {
  const double side = double(p.saccade_ps) / 1e6;
  const double a = p.saccade_amplitude;
  const double corners[4][2] = {{0, 0}, {a, 0}, {0.5 * a, a * std::sqrt(3.0) / 2}, {0, 0}};
  const double phase = std::fmod(t_us, 3 * side) / side;
  const int leg = std::min(2, int(phase));
  const double f = phase - leg;
  ox = corners[leg][0] + f * (corners[leg + 1][0] - corners[leg][0]);
  oy = corners[leg][1] + f * (corners[leg + 1][1] - corners[leg][1]);
}

namespace {

/// ln(I + 8) of the image moved by (ox, oy), bilinear, edges replicated.
void log_frame(const Image8& img, double ox, double oy, std::vector<double>& out) {
  const int w = img.width, h = img.height;
  out.resize(std::size_t(w) * h);
  for (int y = 0; y < h; ++y) {
    const double sy = std::clamp(y - oy, 0.0, double(h - 1));
    const int y0 = std::min(int(sy), h - 2 < 0 ? 0 : h - 2), y1 = std::min(y0 + 1, h - 1);
    const double fy = sy - y0;
    for (int x = 0; x < w; ++x) {
      const double sx = std::clamp(x - ox, 0.0, double(w - 1));
      const int x0 = std::min(int(sx), w - 2 < 0 ? 0 : w - 2), x1 = std::min(x0 + 1, w - 1);
      const double fx = sx - x0;
      const double top = img.at(x0, y0) + fx * (img.at(x1, y0) - img.at(x0, y0));
      const double bottom = img.at(x0, y1) + fx * (img.at(x1, y1) - img.at(x0, y1));
      out[std::size_t(y) * w + x] = std::log(top + fy * (bottom - top) + 8.0);
    }
  }
}

/// One sensor's contrast-threshold events between two frames.
void crossings(const std::vector<double>& l0, const std::vector<double>& l1, double t0, double t1, int w,
               const SaccadeParams& p, aer::Eye eye, const Image8* gt, std::vector<DvsPixel>& state,
               std::vector<Timed>& out) {
  const double refractory = double(p.refractory_ps) / 1e6;
  std::vector<std::pair<double, int>> fired;
  for (std::size_t i = 0; i < l1.size(); ++i) {
    fired.clear();
    contrast_crossings(state[i], l0[i], l1[i], t0, t1, p.contrast_threshold, refractory, fired);
    for (const auto& [t, polarity] : fired) {
      aer::Event e{0, std::uint16_t(i % w), std::uint16_t(i / w), std::uint8_t(polarity), eye, aer::kUnknownDisparity};
      if (gt) {
        double ox, oy;
        saccade_offset(p, t, ox, oy);
        const int sx = int(std::lround(e.x - ox)), sy = int(std::lround(e.y - oy));
        const int g = sx >= 0 && sy >= 0 && sx < gt->width && sy < gt->height ? gt->at(sx, sy) : 0;
        // A point whose right image falls off the right sensor is not seen by it: no match exists.
        e.gt = g && e.x - g >= 0 ? std::uint8_t(std::min(g, 254)) : aer::kUnknownDisparity;
      }
      out.push_back({t, e});
    }
  }
}

}  // namespace

std::vector<aer::Event> saccade_events(const SaccadeParams& p, const Image8& left, const Image8& right,
                                       const Image8& gt) {
  require(left.width == right.width && left.height == right.height && gt.width == left.width &&
              gt.height == left.height && !left.empty(),
          "left, right and ground truth must be one size");
  require(left.width <= aer::kMaxSensorSize && left.height <= aer::kMaxSensorSize, "sensor size outside 1..2048");
  require(p.contrast_threshold > 0 && p.frame_rate > 0 && p.saccade_ps > 0, "bad contrast threshold, frame rate or saccade time");
  const int w = left.width;
  std::vector<DvsPixel> state_l(left.pixels.size()), state_r(left.pixels.size());
  std::vector<double> l0, r0, l1, r1;
  log_frame(left, 0, 0, l0);
  log_frame(right, 0, 0, r0);
  for (std::size_t i = 0; i < l0.size(); ++i) state_l[i].reference = l0[i], state_r[i].reference = r0[i];
  std::vector<Timed> ev_left, ev_right;
  const double frame_us = 1e6 / double(p.frame_rate), end_us = double(p.duration_ps) / 1e6;
  for (std::uint64_t k = 1; double(k) * frame_us <= end_us; ++k) {
    const double t0 = double(k - 1) * frame_us, t1 = double(k) * frame_us;
    double ox, oy;
    saccade_offset(p, t1, ox, oy);
    log_frame(left, ox, oy, l1);
    log_frame(right, ox, oy, r1);
    crossings(l0, l1, t0, t1, w, p, aer::Eye::left, &gt, state_l, ev_left);
    crossings(r0, r1, t0, t1, w, p, aer::Eye::right, nullptr, state_r, ev_right);
    std::swap(l0, l1);
    std::swap(r0, r1);
  }
  return finish(ev_left, ev_right, p.readout_rate);
}

}  // namespace stereovp::kernels
