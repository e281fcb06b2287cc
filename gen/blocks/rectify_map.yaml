# XfOpenCV's rectification map generator (xf::InitUndistortRectifyMapInverse).
type: rectify_map
kind: hls
c_prefix: RECTMAP
description: >-
  Writes the undistortion and rectification maps (mapx, mapy: float32, one
  pixel per clock) of a WIDTH x HEIGHT image from the camera matrix K, the
  distortion coefficients and iR = inv(K' R), which the CPU computes; all
  three in Q12.20 (ap_fixed<32,12>). xf's arithmetic: Q12.20 truncating,
  1/w ~ 2 - w and, with 8 coefficients, 1/(1+t) ~ 1 - t; maps rounded to
  frac_bits fractional bits (xf: 5, what remap uses).
params:
  dist_coeffs: {type: int, default: 5, min: 4, max: 8, description: "DC_SIZE: 4 (k1 k2 p1 p2), 5 (+ k3) or 8 (+ k4 k5 k6)"}
  frac_bits: {type: int, default: 5, min: 1, max: 16, description: fractional bits of the map values (xf 5)}
  wide: {type: bool, default: false, description: "not xf: INV_ROTATION in Q2.30, arithmetic in ap_fixed<48,16>, dividers for 1/w and 1/(1+t), to reach OpenCV's maps"}
checks:
  - {key: dist_coeffs, expr: "dist_coeffs == 4 or dist_coeffs == 5 or dist_coeffs == 8", message: "dist_coeffs {dist_coeffs} must be 4, 5 or 8"}
registers:
  - {name: CAMERA_MATRIX, offset: 0x40, count: 9, stride: 4, description: "K, row major, Q12.20"}
  - {name: DIST_COEFFS, offset: 0x80, count: 8, stride: 4, description: "k1 k2 p1 p2 k3 k4 k5 k6, Q12.20 (unused ones 0)"}
  - {name: INV_ROTATION, offset: 0xC0, count: 9, stride: 4, description: "iR = inv(K' R), row major, Q12.20 (Q2.30 when wide)"}
streams:
  - {name: m_axis_mapx, dir: out, width: 32}
  - {name: m_axis_mapy, dir: out, width: 32}
# Eleven dependent multiply stages of three cycles, the rounding and the
# float conversion: a rough pre-synthesis figure.
latency: 40
resources:
  # No table in xf's documentation. DSP: 32x32-bit products take 4 DSP48E2
  # (27x18), 11-bit x 32-bit ones 2: 6 index products, 2 for x~ (2-w),
  # 3 squares, 3 for kr, 6 for the distortion terms, fx and fy (76); 8
  # coefficients add 4 (16). The wide variant: 48x48-bit products take 6
  # DSP48E2, plus two dividers in LUTs.
  lut: "2500 + 300 * (dist_coeffs == 8) + 6000 * wide"
  ff: "3500 + 400 * (dist_coeffs == 8) + 5000 * wide"
  dsp: "(76 + 16 * (dist_coeffs == 8)) * (2 + wide) // 2"
