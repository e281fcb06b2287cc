# Pre-processing of the mini-census + segmentation-based ADSW matcher (seed 002).
type: adsw_preprocess
kind: hls
c_prefix: ADSWPRE
description: >-
  A 7x7 register window over 8-bit luminance gives each pixel a 12-bit record
  (16-bit stream word): bits 3:0 the luminance segment of the centre column,
  bits 9:4 the six-pixel mini-census, bits 11:10 the AWDE window code from
  the mean absolute deviation of the 7x7 block around the pixel (0 flat,
  1 medium, 2 textured). Edge pixels are replicated.
params:
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per pixel}
registers:
  - {name: MAD_LOW, reset: 4, description: "AWDE: a mean absolute deviation below MAD_LOW is flat (window code 0); latched at ap_start",
     fields: [{name: VALUE, bits: "7:0"}]}
  - {name: MAD_HIGH, reset: 12, description: "AWDE: below MAD_HIGH is medium (code 1), else textured (code 2); a value below MAD_LOW acts as MAD_LOW",
     fields: [{name: VALUE, bits: "7:0"}]}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 16, carries: {record_bits: 12}}
# Two window-generator stages, the 48 absolute differences, a six-level adder
# tree over the 49 terms, then the threshold compare and packing.
latency: 10
window_generator: {size: 7, bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: 6, depth: max_width, bits: pixel_bits}
  # 48 absolute differences, the adder tree to 14 bits, six census and two
  # threshold comparators, the segment's 10-bit sum.
  lut: "48 * 2 * pixel_bits + 47 * 12 + 6 * pixel_bits + 2 * 14 + 10 + 20"
  ff: "49 * pixel_bits + 47 * 12 + 16 + 32"
  dsp: "0"
