# n x n census transform: one bit per neighbour (neighbour < centre), centre skipped.
type: census_transform
kind: hls
c_prefix: CENSUS
description: "n x n census transform; n*n-1 bits packed LSB-first into a 64-bit stream word."
params:
  window: {type: int, default: 7, min: 3, max: 7, odd: true, description: window size n}
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per input pixel}
checks:
  - {key: window, expr: "window * window - 1 <= 64", message: "a {window}x{window} census needs {window * window - 1} bits, more than the 64-bit output stream"}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 64, carries: {census_bits: "window * window - 1"}}
latency: "window + 2"
window_generator: {size: window, bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: "window - 1", depth: max_width, bits: pixel_bits}
  # Calibrated against Yosys synth_xilinx -family xcup (bench/rtl_resources.py,
  # docs/PERFORMANCE.md "Resource estimates against Yosys"). LUT: the 3x3 block
  # (register file, ap_ctrl, stream control, window generator, 8 comparators: 760,
  # fitted) plus a fitted 600 per step of the window size: over 3..7 Yosys's count
  # grows about linearly in the window side, not its area (ABC shares the clamp's
  # column select across rows), and varies by up to 20 % with max_width alone.
  # At the default latency: a longer one adds an SRLC32E per code bit per 32
  # cycles, not counted here.
  lut: "760 + 600 * (window - 3)"
  # FF: the window and its clamped copy (2 x window^2 pixels, structural) plus the
  # shell, counters and the code register (365, fitted).
  ff: "365 + 2 * window * window * pixel_bits"
  # DSP48E2: WIDTH x HEIGHT (frame size) and WIDTH x R (window look-ahead,
  # R = window / 2) unless R is a power of two (a shift).
  dsp: "1 + (1 if (window // 2) & (window // 2 - 1) else 0)"
rtl_datapath: census_transform
