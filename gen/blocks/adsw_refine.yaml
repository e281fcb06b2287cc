# Post-processing of the mini-census + segmentation-based ADSW design (seed 002).
type: adsw_refine
kind: hls
c_prefix: ADSWREF
description: >-
  Refines the left-reference map of adsw_matching with both maps: a
  consistency check (|D_L - D_R| < DELTA and segments of the matched pixels
  within SEG_TOLERANCE) labels each disparity valid or not; a vote x vote
  window votes vertically first, each column's and then the row's result
  decided bit by bit over the valid disparities (bitwise voting), and replaces
  the centre when at least MIN_VOTES pixels voted; invalid pixels are
  inpainted with the smaller of the nearest valid disparities in the row.
  Output: 8-bit disparities, every pixel valid.
params:
  vote_window: {type: int, default: 25, min: 3, max: 63, odd: true, description: "the voting window (25x25 in the seed)"}
  max_disparity: {type: int, default: 64, min: 1, max: 254, description: "D of the matching maps"}
checks:
  - {key: vote_window, expr: "vote_window * vote_window < 4096", message: "a {vote_window}x{vote_window} window's vote counts exceed 12 bits"}
registers:
  - {name: DELTA, reset: 2, description: "consistent when |D_L - D_R| < DELTA, 1..255 (0 reads as 1); latched at ap_start", fields: [{name: VALUE, bits: "7:0"}]}
  - {name: SEG_TOLERANCE, reset: 1, description: "the matched pixels' segments may differ by this, 0..15", fields: [{name: VALUE, bits: "3:0"}]}
  - {name: MIN_VOTES, reset: 1, description: "valid pixels a window needs for its vote, 1..vote_window^2 (0 reads as 1, more as the window's area)", fields: [{name: VALUE, bits: "11:0"}]}
streams:
  - {name: s_axis_disp_left, dir: in, width: 16, carries: {max_disparity: max_disparity}}
  - {name: s_axis_disp_right, dir: in, width: 16, carries: {max_disparity: max_disparity}}
  - {name: m_axis, dir: out, width: 8, max_value: max_disparity}
# Window generator (2), the consistency check (2), the column bit counters
# (clog2 of the window), the row's bit sums (clog2 of the window), the
# comparisons (1) and the inpainting's choice (1). The inpainting waits for
# the row's next valid disparity, so an output row leaves one input row
# later than a plain window block's (the model's lag).
latency: "6 + 2 * clog2(vote_window)"
window_generator: {size: vote_window, bits: 9}
resources:
  line_buffers:
    # Labelled disparities (8 bits + valid) of the window's rows; the right map's row for the check.
    - {name: labelled, rows: "vote_window - 1", depth: max_width, bits: 9}
    - {name: right_row, rows: 1, depth: max_width, bits: 12}
    - {name: inpaint_row, rows: 1, depth: max_width, bits: 9}
  # Per column 8 bit counters and a valid counter over the window's rows (sliding:
  # add the new row, subtract the oldest), the row's 9 sliding sums, the compares.
  lut: "9 * 2 * clog2(vote_window * vote_window) + 9 * 2 * 12 + 8 * 14 + 120"
  ff: "vote_window * 9 * 2 + vote_window * 9 * clog2(vote_window) + 9 * 12 + 120"
  dsp: "0"
