# XfOpenCV's remap (xf::remap): an image rectified through two map streams.
type: remap
kind: hls
c_prefix: REMAP
description: >-
  out(x, y) = src(mapx(x, y), mapy(x, y)) with float32 maps, nearest
  neighbour or bilinear (5 fractional bits, truncated) interpolation; 0
  outside the source. win_rows source rows are held and output row y leaves
  while source row y + win_rows/2 streams in, so a map may move a pixel at
  most win_rows/2 rows; the maps stream in win_rows/2 lines behind the image.
params:
  interpolation: {type: int, default: 1, min: 0, max: 1, description: "INTERPOLATION_TYPE: 0 nearest neighbour (XF_INTERPOLATION_NN), 1 bilinear"}
  win_rows: {type: int, default: 64, min: 2, max: 1024, multiple_of: 2, description: "WIN_ROWS: source rows held; at least twice the largest vertical displacement of the maps"}
streams:
  - {name: s_axis, dir: in, width: 8}
  - {name: s_axis_mapx, dir: in, width: 32}
  - {name: s_axis_mapy, dir: in, width: 32}
  - {name: m_axis, dir: out, width: 8}
# Float to fixed (4), address and bank select (3), BRAM read (2) and, when
# bilinear, the four-tap weighting (4): a rough pre-synthesis figure.
latency: "9 + 4 * interpolation"
resources:
  line_buffers:
    # Bilinear: four banks (row and column parity) of win_rows/2+1 x max_width/2+1
    # pixels; nearest: one memory per row.
    - {name: bilinear_banks, count: "4 * interpolation", rows: 1, depth: "(win_rows // 2 + 1) * (max_width // 2 + 1)", bits: 8}
    - {name: window_rows, count: "win_rows * (1 - interpolation)", rows: 1, depth: max_width, bits: 8}
  # xf documents bilinear HD with WIN_ROWS 64 (300 MHz): BRAM 64 (equal to the
  # banks above), DSP 17, FF 1738, LUT 1593. Nearest is not documented: the
  # same logic is assumed, an upper bound.
  lut: "1593"
  ff: "1738"
  dsp: "17"
