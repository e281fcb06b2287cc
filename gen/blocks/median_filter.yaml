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
  lut: "30 + 9 * window * window * (window * window - 1) // 4"
  ff: "40 + window * window * pixel_bits * 2"
  dsp: "0"
rtl_datapath: median_filter
