# Stereo matching of the mini-census + segmentation-based ADSW design (seed 002).
type: adsw_matching
kind: hls
c_prefix: ADSWMATCH
description: >-
  Adaptive-support-weight matching of the 12-bit pre-processing records of
  both images: per window pixel a weight 2^(2K - kL - kR) from the segment
  differences to the centre in both images plus the Manhattan distance
  (scale-and-truncate), Hamming costs of the mini-census codes shifted by the
  weights, a tree adder, normalisation by the weight sum, and
  winner-take-all over 0..max_disparity, for the left-reference and the
  right-reference map at once (16-bit words: disparity in 7:0, the reference
  pixel's segment in 11:8). The AWDE code selects the window: radius
  max(1, (window-1)/2 >> code). parallel_disparities x parallel_rows units each
  aggregate one window row of one disparity per cycle, per map, so a pixel
  takes ceil((max_disparity+1)/parallel_disparities) x
  ceil(window/parallel_rows) cycles.
params:
  window: {type: int, default: 11, min: 3, max: 31, odd: true, description: "largest aggregation window (AWDE code 0)"}
  max_disparity: {type: int, default: 64, min: 1, max: 254, description: "largest disparity D searched (candidates 0..D)"}
  parallel_disparities: {type: int, default: 13, min: 1, max: 255, description: "Pdis: disparities aggregated in parallel (13: a fifth of the default 65 candidates)"}
  parallel_rows: {type: int, default: 11, min: 1, max: 31, description: "Prow: window rows aggregated in parallel (11: every row of the default window)"}
  ii: {default: "((max_disparity + parallel_disparities) // parallel_disparities) * ((window + parallel_rows - 1) // parallel_rows)",
       description: "cycles per pixel: ceil((max_disparity+1)/Pdis) x ceil(window/Prow)"}
checks:
  - {key: parallel_disparities, expr: "parallel_disparities <= max_disparity + 1", message: "parallel_disparities {parallel_disparities} exceeds the {max_disparity + 1} disparity candidates"}
  - {key: parallel_rows, expr: "parallel_rows <= window", message: "parallel_rows {parallel_rows} exceeds the window's {window} rows"}
  - {key: ii, expr: "ii >= ((max_disparity + parallel_disparities) // parallel_disparities) * ((window + parallel_rows - 1) // parallel_rows)",
     message: "ii {ii} is below the {((max_disparity + parallel_disparities) // parallel_disparities) * ((window + parallel_rows - 1) // parallel_rows)} cycles per pixel that {parallel_disparities} x {parallel_rows} units need"}
registers:
  - {name: WEIGHT_LIMIT, reset: 3, description: "K: largest weight shift per image, 1..6 (0 reads as 1, more as 6); latched at ap_start",
     fields: [{name: VALUE, bits: "2:0"}]}
  - {name: SPATIAL_SHIFT, reset: 2, description: "the Manhattan distance is divided by 2^SPATIAL_SHIFT, 0..4 (more reads as 4); latched at ap_start",
     fields: [{name: VALUE, bits: "2:0"}]}
  - {name: MAX_DISPARITY, reset: max_disparity, fields: [{name: VALUE, bits: "7:0"}],
     description: "largest disparity d searched at run time (candidates 0..d), at most max_disparity; a larger value searches max_disparity. Timing stays that of max_disparity"}
streams:
  - {name: s_axis_left, dir: in, width: 16, carries: {record_bits: 12}}
  - {name: s_axis_right, dir: in, width: 16, carries: {record_bits: 12}}
  - {name: m_axis_disp_left, dir: out, width: 16, carries: {max_disparity: max_disparity}}
  - {name: m_axis_disp_right, dir: out, width: 16, carries: {max_disparity: max_disparity}}
# Window generator (2), weight generator (2), Hamming and shift (1), the tree
# adders over a row and over the Prow rows, the pass accumulator over the
# ii passes, a 20-stage radix-2 divider for the normalisation, the WTA tree.
latency: "ii + 5 + clog2(window) + clog2(parallel_rows) + 20 + clog2(parallel_disparities) + 1"
window_generator: {size: window, bits: 12}
resources:
  line_buffers:
    # The window generator's rows of left records, and the right records' rows beside them.
    - {name: left_records, rows: "window - 1", depth: max_width, bits: 12}
    - {name: right_records, rows: "window - 1", depth: max_width, bits: 12}
  # Per unit and map: window weight generators (two 4-bit differences, add,
  # saturate: ~16 LUT), popcount and shifter (~12 LUT) and a tree adder of
  # window terms (~18 LUT); per disparity and map a 20-bit divider (~400 LUT)
  # and a WTA comparator; the right window's registers slide over D+window columns.
  lut: "2 * (parallel_disparities * parallel_rows * window * 46 + parallel_disparities * 420) + 300"
  ff: "2 * (parallel_disparities * parallel_rows * window * 20 + parallel_disparities * 420) + 2 * (max_disparity + window) * window * 12"
  dsp: "0"
