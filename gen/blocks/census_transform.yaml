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
  lut: "40 + 10 * (window * window - 1)"
  ff: "60 + window * window * pixel_bits + 64"
  dsp: "0"
rtl_datapath: census_transform
