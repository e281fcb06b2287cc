# Pre-processing of the cross-based design with tophat (seed 003).
type: crossb_preprocess
kind: hls
c_prefix: CROSSBPRE
description: >-
  Per pixel a 20-bit record (32-bit stream word) from 8-bit luminance:
  bits 7:0 the luminance, bits 13:8 the six-pixel mini-census of a 5x5
  window, bits 19:14 the mini-census of the white tophat image (the pixel
  minus the opening by a vertical line of 2 tophat_radius + 1 pixels).
  A column of erosion and dilation comparators over 4 tophat_radius + 5 rows
  feeds five tophat rows to the census; edge pixels are replicated.
params:
  tophat_radius: {type: int, default: 3, min: 1, max: 7, description: "r: the structuring element is a vertical line of 2 r + 1 pixels (3 in the seed)"}
  pixel_bits: {type: int, default: 8, min: 8, max: 8, description: bits per pixel}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: m_axis, dir: out, width: 32, carries: {record_bits: 20}}
# Window generator (2), the erosion's and the dilation's comparator trees
# (clog2(2 r + 1) each), the subtraction (1), the census comparators and
# packing (2).
latency: "5 + 2 * clog2(2 * tophat_radius + 1)"
window_generator: {size: "4 * tophat_radius + 5", bits: pixel_bits}
resources:
  line_buffers:
    - {name: lines, rows: "4 * tophat_radius + 4", depth: max_width, bits: pixel_bits}
  # Per tophat row (5): 2 r + 1 erosions of 2 r + 1 rows and one dilation of
  # them, 8-bit min/max comparators (~2 pixel_bits LUT each); 5 subtractors; two
  # census codes of six comparators over 5 columns of Y and T.
  lut: "5 * ((2 * tophat_radius + 1) * 2 * tophat_radius + 2 * tophat_radius) * 2 * pixel_bits + 5 * pixel_bits + 12 * pixel_bits + 60"
  ff: "(4 * tophat_radius + 5) * pixel_bits + 2 * 5 * 5 * pixel_bits + 5 * (2 * tophat_radius + 1) * pixel_bits + 32 + 32"
  dsp: "0"
