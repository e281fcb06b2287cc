# Stereo matching of the cross-based design with tophat (seed 003).
type: crossb_matching
kind: hls
c_prefix: CROSSBMATCH
description: >-
  Cross-based support-region matching of the 20-bit pre-processing records of
  both images: per pixel four arms (|Y(q) - Y(p)| < TAU, up to max_arm, at
  least 1: a 3x3 cross at least); the cost of seed 003's equation (1), the
  Hamming distance of the mini-census codes plus TOPHAT_WEIGHT times that of
  the tophat census codes; aggregation vertical first (per column over its
  own vertical arms) then over the pixel's horizontal arms by an integral
  row; winner-take-all over 0..max_disparity, for the left-reference and the
  right-reference map at once (16-bit words: disparity in 7:0, the reference
  pixel's luminance in 15:8). parallel_disparities units per map each
  aggregate one disparity's column and integral per cycle, so a pixel takes
  ceil((max_disparity+1)/parallel_disparities) cycles.
params:
  max_arm: {type: int, default: 15, min: 1, max: 31, description: "L: the longest arm (a region spans at most 2 L + 1 rows and columns)"}
  max_disparity: {type: int, default: 64, min: 1, max: 254, description: "largest disparity D searched (candidates 0..D)"}
  parallel_disparities: {type: int, default: 13, min: 1, max: 255, description: "Pdis: disparities aggregated in parallel per map (13: a fifth of the default 65 candidates)"}
  ii: {default: "(max_disparity + parallel_disparities) // parallel_disparities",
       description: "cycles per pixel: ceil((max_disparity+1)/Pdis)"}
checks:
  - {key: parallel_disparities, expr: "parallel_disparities <= max_disparity + 1", message: "parallel_disparities {parallel_disparities} exceeds the {max_disparity + 1} disparity candidates"}
  - {key: ii, expr: "ii >= (max_disparity + parallel_disparities) // parallel_disparities",
     message: "ii {ii} is below the {(max_disparity + parallel_disparities) // parallel_disparities} cycles per pixel that {parallel_disparities} units need"}
registers:
  - {name: TAU, reset: 20, description: "arms grow while |Y(q) - Y(p)| < TAU, 1..255 (0 reads as 1); latched at ap_start",
     fields: [{name: VALUE, bits: "7:0"}]}
  - {name: TOPHAT_WEIGHT, reset: 1, description: "multiplier of the tophat census's Hamming distance, 0..3 (0: census alone); latched at ap_start",
     fields: [{name: VALUE, bits: "1:0"}]}
  - {name: MAX_DISPARITY, reset: max_disparity, fields: [{name: VALUE, bits: "7:0"}],
     description: "largest disparity d searched at run time (candidates 0..d), at most max_disparity; a larger value searches max_disparity. Timing stays that of max_disparity"}
streams:
  - {name: s_axis_left, dir: in, width: 32, carries: {record_bits: 20}}
  - {name: s_axis_right, dir: in, width: 32, carries: {record_bits: 20}}
  - {name: m_axis_disp_left, dir: out, width: 16, carries: {max_disparity: max_disparity}}
  - {name: m_axis_disp_right, dir: out, width: 16, carries: {max_disparity: max_disparity}}
# Window generator (2), the arms' comparator chains (max_arm, in parallel
# with the costs: Hamming and weight 2), the column adder tree over 2 L + 1
# rows, the integral row's add and two-tap subtract (2), the pass
# accumulator over the ii passes, the WTA tree over the units.
latency: "ii + 4 + clog2(2 * max_arm + 1) + 2 + clog2(parallel_disparities) + 1"
window_generator: {size: "2 * max_arm + 1", bits: 20}
resources:
  line_buffers:
    # The window generator's rows of both images' records.
    - {name: left_records, rows: "2 * max_arm", depth: max_width, bits: 20}
    - {name: right_records, rows: "2 * max_arm", depth: max_width, bits: 20}
  # Per unit and map: 2 L + 1 cost terms (two 6-bit popcounts, the weight's
  # shift-add, the arm mask: ~26 LUT) and the masked column adder tree (~10 LUT
  # per term), the integral subtract and the WTA comparator (~60); per map the
  # four arm comparator chains of L 8-bit compares (~10 LUT each).
  lut: "2 * (parallel_disparities * ((2 * max_arm + 1) * 36 + 60) + 4 * max_arm * 10) + 300"
  # The other image's codes slide over D + 2 L + 1 columns of 2 L + 1 rows (12
  # bits each), per map; the integral rows hold 2 L + 1 column sums of every
  # candidate (17 bits); the arms (5 bits x 4) of a row of 2 L + 1 columns.
  ff: "2 * (max_disparity + 2 * max_arm + 1) * (2 * max_arm + 1) * 12 + 2 * (max_disparity + 1) * (2 * max_arm + 1) * 17 + 2 * (2 * max_arm + 1) * 20"
  dsp: "0"
