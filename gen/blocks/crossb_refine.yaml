# Refinement of the cross-based design with tophat (seed 003).
type: crossb_refine
kind: hls
c_prefix: CROSSBREF
description: >-
  Refines the left-reference map of crossb_matching with both maps: a
  left-right consistency check (|D_L - D_R| < DELTA) marks reliable pixels;
  local high-confidence voting (seed 003's equation 3) gives each pixel the
  disparity most reliable pixels of its cross-based region hold (the
  matcher's arms, rebuilt from the luminance the maps carry, TAU and
  max_arm); pixels whose region holds no reliable pixel are inpainted with
  the smaller of the nearest voted disparities in the row. Output: 8-bit
  disparities, every pixel valid. parallel_disparities histogram units each
  count one disparity's column and integral per cycle.
params:
  max_arm: {type: int, default: 15, min: 1, max: 31, description: "L of the regions (the matcher's)"}
  max_disparity: {type: int, default: 64, min: 1, max: 254, description: "D of the matching maps"}
  parallel_disparities: {type: int, default: 13, min: 1, max: 255, description: "disparity bins counted in parallel"}
  ii: {default: "(max_disparity + parallel_disparities) // parallel_disparities",
       description: "cycles per pixel: ceil((max_disparity+1)/parallel_disparities)"}
checks:
  - {key: parallel_disparities, expr: "parallel_disparities <= max_disparity + 1", message: "parallel_disparities {parallel_disparities} exceeds the {max_disparity + 1} disparity candidates"}
  - {key: ii, expr: "ii >= (max_disparity + parallel_disparities) // parallel_disparities",
     message: "ii {ii} is below the {(max_disparity + parallel_disparities) // parallel_disparities} cycles per pixel that {parallel_disparities} units need"}
registers:
  - {name: TAU, reset: 20, description: "the regions' similarity threshold, 1..255 (0 reads as 1), as the matcher's; latched at ap_start",
     fields: [{name: VALUE, bits: "7:0"}]}
  - {name: DELTA, reset: 2, description: "reliable when |D_L - D_R| < DELTA, 1..255 (0 reads as 1); latched at ap_start",
     fields: [{name: VALUE, bits: "7:0"}]}
streams:
  - {name: s_axis_disp_left, dir: in, width: 16, carries: {max_disparity: max_disparity}}
  - {name: s_axis_disp_right, dir: in, width: 16, carries: {max_disparity: max_disparity}}
  - {name: m_axis, dir: out, width: 8, max_value: max_disparity}
# Window generator (2), the consistency check (2), the column counters'
# adder tree over 2 L + 1 rows, the integral (2), the pass maximum and the
# argmax tree over the units, the inpainting's choice (1). The inpainting
# waits for the row's next voted disparity, so an output row leaves one
# input row later than a plain window block's (the model's lag).
latency: "ii + 6 + clog2(2 * max_arm + 1) + clog2(parallel_disparities) + 1"
window_generator: {size: "2 * max_arm + 1", bits: 17}
resources:
  line_buffers:
    # Labelled disparities (8 bits + reliable + 8-bit luminance) of the window's rows; the right map's row.
    - {name: labelled, rows: "2 * max_arm", depth: max_width, bits: 17}
    - {name: right_row, rows: 1, depth: max_width, bits: 8}
    - {name: inpaint_row, rows: 1, depth: max_width, bits: 9}
  # Per unit: 2 L + 1 equality compares (~4 LUT) and a column counter tree
  # (~4 LUT per term), the integral subtract and the argmax compare (~50);
  # the four arm comparator chains.
  lut: "parallel_disparities * ((2 * max_arm + 1) * 8 + 50) + 4 * max_arm * 10 + 200"
  ff: "(max_disparity + 1) * (2 * max_arm + 1) * 10 + (2 * max_arm + 1) * 20 + 200"
  dsp: "0"
