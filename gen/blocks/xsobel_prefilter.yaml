# The x-Sobel prefilter of OpenCV's StereoBM (PREFILTER_XSOBEL) as a streaming block.
type: xsobel_prefilter
kind: hls
c_prefix: XSOBEL
description: >-
  3x3 horizontal Sobel derivative of 8-bit pixels, clipped to +-PRE_FILTER_CAP
  and offset by it (output 0..2*cap), rows reflected at the top and bottom
  (BORDER_REFLECT_101); the first and last column, and the last row of an
  odd-height frame, are PRE_FILTER_CAP, as in OpenCV's StereoBM prefilter.
params:
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per pixel}
registers:
  - {name: PRE_FILTER_CAP, reset: 31, description: "StereoBM preFilterCap, 1..63 (0 reads as 1); latched at ap_start",
     fields: [{name: VALUE, bits: "5:0"}]}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 8}
# Two window-generator stages, the three-term derivative, then clip and offset.
latency: 4
window_generator: {size: 3, bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: 2, depth: max_width, bits: pixel_bits}
  # Three 9-bit differences, one shift-add tree to 11 bits, a clip and an offset.
  lut: "3 * (pixel_bits + 1) + 2 * (pixel_bits + 3) + 2 * 8"
  ff: "9 * pixel_bits + 3 * (pixel_bits + 1) + (pixel_bits + 3) + 8"
  dsp: "0"
