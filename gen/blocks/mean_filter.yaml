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
  lut: "60 + 12 * window * window"
  ff: "80 + window * window * pixel_bits + 16 * window"
  dsp: "1"
rtl_datapath: mean_filter
