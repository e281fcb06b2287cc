# XfOpenCV's local block matcher (xf::StereoBM) as a streaming block.
type: stereo_bm
kind: hls
c_prefix: SBM
description: >-
  x-Sobel prefilter clipped to +-PRE_FILTER_CAP (first and last rows and
  columns PRE_FILTER_CAP), SAD over a window x window block for ndisp
  disparities from MIN_DISPARITY, winner take all (the largest disparity on a
  tie), uniqueness and texture checks; Q12.4 disparities (4 fractional bits),
  0 = invalid, as xf documents. parallel_units SAD units compute
  parallel_units disparities at a time, so a pixel takes
  ndisp / parallel_units cycles (xf's ROWS x COLS x NDISP/PU frame time).
params:
  window: {type: int, default: 15, min: 5, max: 21, odd: true, description: SAD window side (WSIZE)}
  ndisp: {type: int, default: 64, min: 2, max: 1024, description: number of disparities searched (NDISP)}
  parallel_units: {type: int, default: 16, min: 1, max: 1024, description: disparities computed in parallel (NDISP_UNITS)}
  ii: {default: "ndisp // parallel_units", description: "cycles per pixel: ndisp / parallel_units (xf's NDISP/PU passes)"}
checks:
  - {key: parallel_units, expr: "ndisp % parallel_units == 0", message: "parallel_units {parallel_units} does not divide ndisp {ndisp}"}
  - {key: ii, expr: "ii >= ndisp // parallel_units", message: "ii {ii} is below the {ndisp // parallel_units} cycles per pixel that {parallel_units} parallel units need for {ndisp} disparities"}
registers:
  - {name: PRE_FILTER_CAP, reset: 31, description: "preFilterCap, 1..63 (0 reads as 1); latched at ap_start", fields: [{name: VALUE, bits: "5:0"}]}
  - {name: MIN_DISPARITY, reset: 0, description: "minDisparity: the search covers MIN_DISPARITY .. MIN_DISPARITY + ndisp - 1 (at most 4095 in all)", fields: [{name: VALUE, bits: "11:0"}]}
  - {name: UNIQUENESS_RATIO, reset: 15, description: "uniquenessRatio in percent, 0 = off", fields: [{name: VALUE, bits: "15:0"}]}
  - {name: TEXTURE_THRESHOLD, reset: 10, description: "textureThreshold: sum |L - cap| over the window below it is invalid", fields: [{name: VALUE, bits: "23:0"}]}
streams:
  - {name: s_axis_left, dir: in, width: 8}
  - {name: s_axis_right, dir: in, width: 8}
  - {name: m_axis_disp, dir: out, width: 16}
# Sobel and clip (4), the window's column adder tree, the SAD update (2), the
# minimum tree over the units, the uniqueness test (2) and the sub-pixel
# divider (about 20 stages): a rough pre-synthesis figure to replace with the
# synthesis report's.
latency: "28 + clog2(window) + clog2(parallel_units)"
resources:
  line_buffers:
    # xf's Sobel: two rows per image; the SAD stage: window rows per image, one memory each.
    - {name: prefilter_lines, count: 2, rows: 2, depth: max_width, bits: 8}
    - {name: sad_lines, count: "2 * window", rows: 1, depth: "max_width + window - 1", bits: 8}
    # Per column, across the NDISP/PU passes: minsad, mind, skip, skip_val,
    # edge_neighbor, edge, minsad_p, minsad_n (32+16+1+5x32 bits).
    - {name: pass_state, rows: 1, depth: "max_width + window - 1", bits: 209}
  # Fitted to xf's table (HD: 5_16_2, 9_32_4, 11_32_32, 15_128_32, 21_64_16 at
  # 300 MHz, Vivado HLS 2019.1): LUT within 0.2 %, FF within 6 %, DSP exact;
  # BRAM 2 x window + 28 at 1920 columns against xf's 2 x window + 27.
  lut: "4924 + 721 * parallel_units + 32 * window * window"
  ff: "3989 + 905 * parallel_units + 27 * window * window"
  dsp: "20"
