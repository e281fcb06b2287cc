# k x k median of disparities (final clean-up of the census pipeline).
type: median_filter
kind: hls
c_prefix: MEDIAN
description: "k x k median filter of 8-bit disparities (sorting network)."
params:
  window: {type: int, default: 3, min: 3, max: 7, odd: true, description: window size k}
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per disparity}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 8}
latency: "window * window // 2 + 3"
window_generator: {size: window, bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: "window - 1", depth: max_width, bits: pixel_bits}
  # Calibrated against Yosys synth_xilinx -family xcup (bench/rtl_resources.py,
  # docs/PERFORMANCE.md "Resource estimates against Yosys"). LUT: the shell and the
  # window generator as the census transform's (760 + 600 per window step), plus
  # the rank network: window^2 (window^2 - 1) / 2 pair comparators and window^2
  # rank counters of window^2 - 1 bits, 8 LUT per pair (fitted).
  lut: "760 + 600 * (window - 3) + 4 * window * window * (window * window - 1)"
  # FF: the window and its clamped copy, the two delayed copies of the window for
  # the select (4 x window^2 pixels), the pair bits and the one-hot rank
  # (structural), plus the shell (368, fitted).
  ff: "368 + 4 * window * window * pixel_bits + window * window * (window * window + 1) // 2"
  # DSP48E2: WIDTH x HEIGHT (frame size) and WIDTH x R (window look-ahead,
  # R = window / 2) unless R is a power of two (a shift).
  dsp: "1 + (1 if (window // 2) & (window // 2 - 1) else 0)"
rtl_datapath: median_filter
