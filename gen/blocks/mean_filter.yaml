# k x k arithmetic mean prefilter of the census pipeline.
type: mean_filter
kind: hls
c_prefix: MEAN
description: "k x k arithmetic mean of 8-bit pixels, 1 pixel in / 1 out per ii cycles."
params:
  window: {type: int, default: 3, min: 3, max: 15, odd: true, description: window size k}
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per pixel}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 8}
latency: "window + 3"
window_generator: {size: window, bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: "window - 1", depth: max_width, bits: pixel_bits}
  # Calibrated against Yosys synth_xilinx -family xcup (bench/rtl_resources.py,
  # docs/PERFORMANCE.md "Resource estimates against Yosys"). LUT: the 3x3 block
  # (register file, ap_ctrl, stream control, window generator, adder tree: 787,
  # measured) plus a fitted 116 per further window pixel (the clamp's column select
  # and the adder tree grow with the pixels). At the default latency: a longer one
  # adds an SRLC32E per output bit per 32 cycles, not counted here.
  lut: "787 + 116 * (window * window - 9)"
  # FF: the window and its clamped copy (2 x window^2 pixels, structural) plus the
  # shell, counters and datapath registers (380, fitted).
  ff: "380 + 2 * window * window * pixel_bits"
  # DSP48E2: WIDTH x HEIGHT (frame size), the divider's multiply by a constant, and
  # WIDTH x R (window look-ahead, R = window / 2) unless R is a power of two (a shift).
  dsp: "2 + (1 if (window // 2) & (window // 2 - 1) else 0)"
rtl_datapath: mean_filter
