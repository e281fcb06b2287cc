// xf::InitUndistortRectifyMapInverse's kernel: bit for bit against an
// emulation of its ap_fixed types (a value type that rounds and wraps as the
// declaration says, driven statement by statement like the HLS source), and
// against cv::initUndistortRectifyMap: within xf's own error (the 1/32-pixel
// grid and its first-order reciprocals), and within 0.01 px once the block
// divides and keeps 16 fractional bits.
#include "models/kernels/rectify_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "sw/lib/stereo_calibration.h"
#include "tests/models/kernels/kernel_test_util.h"

namespace stereovp::kernels {
namespace {

std::int32_t to_q12_20(double v) { return stereo_fixed_word(v, 20); }
double from_q12_20(std::int32_t raw) { return std::ldexp(double(raw), -20); }

// ap_fixed<W, I, Q, O>: value = raw / 2^(W - I); arithmetic is exact, a
// cast quantises (truncation or round-half-up) and wraps or saturates.
__extension__ typedef __int128 Raw;

struct Fixed {
  Raw raw = 0;
  int frac = 0;
};
Fixed integer(long v) { return {v, 0}; }
// raw x 2^n: a left shift of a negative value is undefined before C++20.
Fixed aligned(Fixed a, int frac) { return {a.raw * (Raw{1} << (frac - a.frac)), frac}; }
Fixed operator*(Fixed a, Fixed b) { return {a.raw * b.raw, a.frac + b.frac}; }
Fixed operator+(Fixed a, Fixed b) {
  const int f = std::max(a.frac, b.frac);
  return {aligned(a, f).raw + aligned(b, f).raw, f};
}
Fixed operator-(Fixed a, Fixed b) { return a + Fixed{-b.raw, b.frac}; }
Fixed cast(Fixed a, int w, int i, bool round = false, bool saturate = false) {
  const int f = w - i;
  Raw raw = a.raw;
  if (a.frac > f) {
    const Raw unit = Raw{1} << (a.frac - f);
    if (round) raw += unit / 2;
    raw = raw >= 0 ? raw / unit : -((-raw + unit - 1) / unit);  // floor
  } else {
    raw *= Raw{1} << (f - a.frac);
  }
  const Raw half = Raw{1} << (w - 1);
  if (saturate) raw = std::clamp<Raw>(raw, -half, half - 1);
  else raw = ((raw + half) % (2 * half) + 2 * half) % (2 * half) - half;
  return {raw, f};
}
Fixed q(std::int32_t raw) { return {raw, 20}; }
Fixed frame(Fixed a) { return cast(a, 32, 12); }  // FRAMET = ap_fixed<32,12>

// The HLS kernel's statements for pixel (j, i); maps of 1 + 11 integer bits (1920 x 1080).
std::pair<float, float> emulate(const RectifyMapInputs& in, int dc, int i, int j) {
  const std::int32_t* ir = in.inv_rotation;
  const Fixed k1 = q(in.dist[0]), k2 = q(in.dist[1]), p1 = q(in.dist[2]), p2 = q(in.dist[3]);
  const Fixed k3 = dc >= 5 ? q(in.dist[4]) : Fixed{}, k4 = dc >= 8 ? q(in.dist[5]) : Fixed{};
  const Fixed k5 = dc >= 8 ? q(in.dist[6]) : Fixed{}, k6 = dc >= 8 ? q(in.dist[7]) : Fixed{};
  const Fixed I = integer(i), J = integer(j), one = integer(1), two = integer(2);
  const Fixed xt = frame(I * q(ir[1]) + J * q(ir[0]) + q(ir[2]));
  const Fixed yt = frame(I * q(ir[4]) + J * q(ir[3]) + q(ir[5]));
  const Fixed w = frame(I * q(ir[7]) + J * q(ir[6]) + q(ir[8]));
  const Fixed winv = frame(two - w);
  const Fixed x = frame(xt * winv), y = frame(yt * winv);
  const Fixed x2t = x * x, y2t = y * y;
  const Fixed xy2 = frame(two * x * y), r2 = frame(x2t + y2t), x2 = frame(x2t), y2 = frame(y2t);
  Fixed kr = frame(one + frame(frame(k3 * r2 + k2) * r2 + k1) * r2);
  const Fixed krd = frame(frame(frame(k6 * r2 + k5) * r2 + k4) * r2);
  if (dc > 5) kr = frame(kr * frame(one - krd));
  const Fixed u = q(in.camera[0]) * (frame(x * kr) + frame(p1 * xy2) + frame(p2 * (two * x2 + r2))) + q(in.camera[2]);
  const Fixed v = q(in.camera[4]) * (frame(y * kr) + frame(p1 * (r2 + two * y2)) + frame(p2 * xy2)) + q(in.camera[5]);
  const Fixed uq = cast(u, 17, 12, true, true), vq = cast(v, 17, 12, true, true);
  return {float(std::ldexp(double(uq.raw), -5)), float(std::ldexp(double(vq.raw), -5))};
}

struct Camera {
  cv::Matx33d k, knew, r;
  std::vector<double> dist;
};

Camera camera(int coefficients) {
  Camera c{cv::Matx33d(1862.76, 0, 956.97, 0, 1927.2, 535.796, 0, 0, 1),
           cv::Matx33d(1850, 0, 960, 0, 1850, 540, 0, 0, 1), cv::Matx33d(), {}};
  cv::Rodrigues(cv::Vec3d(0.0011, -0.0235, -0.0025), c.r);  // the thesis's left rotation, roughly
  c.dist = {-0.362, 0.0724, 0.0011, -0.0007, 0.0015};
  if (coefficients == 8) c.dist = {-0.362, 0.7235, 0.0011, -0.0007, 0.0, 0.0, 0.0, 0.7796};  // the thesis's k6 model
  if (coefficients == 4) c.dist.resize(4);
  return c;
}

RectifyMapInputs inputs(const Camera& c, int ir_frac = 20) {
  RectifyMapInputs in;
  const cv::Matx33d ir = (c.knew * c.r).inv();
  for (int i = 0; i < 9; ++i) {
    in.camera[i] = to_q12_20(c.k.val[i]);
    in.inv_rotation[i] = stereo_fixed_word(ir.val[i], ir_frac);
  }
  for (std::size_t i = 0; i < c.dist.size(); ++i) in.dist[i] = to_q12_20(c.dist[i]);
  return in;
}

// 1920x1080 maps with every `step`-th row computed (the others stay 0).
RectifyMaps sampled_maps(const RectifyMapInputs& in, const RectifyMapParams& p, int step) {
  const RectifyMapRows rows(in, p, 1920);
  RectifyMaps maps{MapImage(1920, 1080), MapImage(1920, 1080)};
  for (int i = 0; i < 1080; i += step) rows.line(i, maps.x.row(i), maps.y.row(i));
  return maps;
}

RectifyMapParams xf_params(int coefficients) {
  RectifyMapParams p;
  p.dist_coeffs = coefficients;
  return p;
}

TEST(RectifyMap, TheFirmwaresQ12_20IsTruncatedTowardsMinusInfinity) {
  EXPECT_EQ(to_q12_20(1.0), 1 << 20);
  EXPECT_EQ(to_q12_20(-1.0 / (1 << 21)), -1);
  EXPECT_EQ(to_q12_20(1.0 / (1 << 21)), 0);
  EXPECT_EQ(to_q12_20(2048.0), std::numeric_limits<std::int32_t>::min()) << "wraps like ap_fixed<32,12>";
  EXPECT_DOUBLE_EQ(from_q12_20(to_q12_20(-3.25)), -3.25);
}

TEST(RectifyMap, EqualsTheApFixedEmulationBitForBit) {
  for (int dc : {4, 5, 8}) {
    const RectifyMapInputs in = inputs(camera(dc));
    const RectifyMapRows rows(in, xf_params(dc), 1920);
    std::vector<float> mx(1920), my(1920);
    for (int i = 0; i < 1080; i += 37) {
      rows.line(i, mx.data(), my.data());
      for (int j = 0; j < 1920; j += 7) {
        const auto [u, v] = emulate(in, dc, i, j);
        ASSERT_EQ(mx[j], u) << dc << " coefficients, pixel " << j << "," << i;
        ASSERT_EQ(my[j], v) << dc << " coefficients, pixel " << j << "," << i;
      }
    }
  }
}

// The model in double from the Q12.20 words the block receives, with xf's two
// approximations: xf's maps lie within half their grid step (1/64 px) and
// the truncations' few thousandths of a pixel. OpenCV's maps (double, exact
// parameters) are pixels away: the 20 fractional bits of iR.
TEST(RectifyMap, WithinItsGridOfTheModelWithXfsApproximations) {
  for (int dc : {5, 8}) {
    const Camera c = camera(dc);
    const RectifyMapInputs in = inputs(c);
    const RectifyMaps maps = sampled_maps(in, xf_params(dc), 7);
    cv::Mat mx, my;
    cv::initUndistortRectifyMap(c.k, c.dist, c.r, c.knew, cv::Size(1920, 1080), CV_32FC1, mx, my);
    auto v = [](std::int32_t raw) { return from_q12_20(raw); };
    const std::int32_t* ir = in.inv_rotation;
    double d[8];
    for (int i = 0; i < 8; ++i) d[i] = v(in.dist[i]);
    double worst = 0, worst_cv = 0;
    for (int i = 0; i < 1080; i += 7)
      for (int j = 0; j < 1920; j += 7) {
        const double xt = v(ir[0]) * j + v(ir[1]) * i + v(ir[2]), yt = v(ir[3]) * j + v(ir[4]) * i + v(ir[5]);
        const double w = v(ir[6]) * j + v(ir[7]) * i + v(ir[8]);
        const double x = xt * (2 - w), y = yt * (2 - w), r2 = x * x + y * y;
        double kr = 1 + ((d[4] * r2 + d[1]) * r2 + d[0]) * r2;
        if (dc == 8) kr *= 1 - ((d[7] * r2 + d[6]) * r2 + d[5]) * r2;
        const double u = v(in.camera[0]) * (x * kr + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x)) + v(in.camera[2]);
        const double vv = v(in.camera[4]) * (y * kr + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y) + v(in.camera[5]);
        worst = std::max({worst, std::abs(maps.x.at(j, i) - u), std::abs(maps.y.at(j, i) - vv)});
        worst_cv = std::max({worst_cv, double(std::abs(maps.x.at(j, i) - mx.at<float>(i, j))),
                             double(std::abs(maps.y.at(j, i) - my.at<float>(i, j)))});
      }
    // Half a grid step, and up to five Q12.20 truncations on the way (x, kr, and the three terms) times f.
    const double truncations = 5 * std::ldexp(1.0, -20) * std::max(c.k(0, 0), c.k(1, 1));
    EXPECT_LE(worst, 1.0 / 64 + truncations) << dc << " coefficients";
    RecordProperty("max_px_from_opencv_" + std::to_string(dc), std::to_string(worst_cv));
    EXPECT_GT(worst_cv, 0.5) << "xf's maps are not expected to reach OpenCV's";
  }
}

TEST(RectifyMap, DividingWithWiderWordsIsWithinAHundredthOfAPixelOfOpenCv) {
  for (int dc : {5, 8}) {
    const Camera c = camera(dc);
    RectifyMapParams p = xf_params(dc);
    p.frac_bits = 16;
    p.wide = true;
    const RectifyMaps maps = sampled_maps(inputs(c, 30), p, 3);
    cv::Mat mx, my;
    cv::initUndistortRectifyMap(c.k, c.dist, c.r, c.knew, cv::Size(1920, 1080), CV_32FC1, mx, my);
    double worst = 0;
    for (int i = 0; i < 1080; i += 3)
      for (int j = 0; j < 1920; ++j)
        worst = std::max({worst, double(std::abs(maps.x.at(j, i) - mx.at<float>(i, j))),
                          double(std::abs(maps.y.at(j, i) - my.at<float>(i, j)))});
    EXPECT_LE(worst, 0.01) << dc << " coefficients";
  }
}

TEST(RectifyMap, RejectsWhatXfRejects) {
  RectifyMapParams p;
  p.dist_coeffs = 6;
  EXPECT_THROW(rectify_map(RectifyMapInputs{}, p, 8, 8), std::invalid_argument);
  EXPECT_THROW(rectify_map(RectifyMapInputs{}, RectifyMapParams{}, 1921, 8), std::invalid_argument);
}

}  // namespace
}  // namespace stereovp::kernels
