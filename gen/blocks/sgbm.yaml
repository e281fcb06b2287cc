# XfOpenCV's semi-global matcher (xf::SemiGlobalBM) as a streaming block.
type: sgbm
kind: hls
c_prefix: SGBM
description: >-
  5x5 census (24 bits, zero border), Hamming cost for ndisp disparities,
  SGM aggregation with penalties P1 and P2 along `directions` paths (2: from
  the left and the upper left; 3: and from above; 4: and from the upper
  right), winner take all (the smallest disparity on a tie); 8-bit integer
  disparities, no invalid value. parallel_units units aggregate
  parallel_units disparities every 2 cycles (xf's optimisation loop runs at
  II 2), so a pixel takes 2 x ndisp / parallel_units cycles.
params:
  ndisp: {type: int, default: 64, min: 2, max: 256, description: number of disparities 0..ndisp-1 (NDISP)}
  parallel_units: {type: int, default: 32, min: 1, max: 256, description: disparities aggregated in parallel (PU)}
  directions: {type: int, default: 4, min: 2, max: 4, description: "aggregation paths R: 2, 3 or 4"}
  ii: {default: "2 * ndisp // parallel_units", description: "cycles per pixel: 2 x ndisp / parallel_units (xf's passes at II 2)"}
checks:
  - {key: parallel_units, expr: "ndisp % parallel_units == 0", message: "parallel_units {parallel_units} does not divide ndisp {ndisp}"}
  - {key: ii, expr: "ii >= 2 * ndisp // parallel_units", message: "ii {ii} is below the {2 * ndisp // parallel_units} cycles per pixel that {parallel_units} parallel units need for {ndisp} disparities (2 per pass)"}
registers:
  - {name: P1, reset: 20, description: "small penalty; P1 < P2 (else the start is rejected)", fields: [{name: VALUE, bits: "7:0"}]}
  - {name: P2, reset: 40, description: "large penalty, at most 100 (else the start is rejected)", fields: [{name: VALUE, bits: "7:0"}]}
streams:
  - {name: s_axis_left, dir: in, width: 8}
  - {name: s_axis_right, dir: in, width: 8}
  - {name: m_axis_disp, dir: out, width: 8}
# Census (3), Hamming (3), one aggregation pass (about 8) and the minimum tree
# over the units: a rough pre-synthesis figure.
latency: "16 + clog2(parallel_units)"
resources:
  line_buffers:
    # xf's census: five rows per image, one memory each; Lr and Lr_min: one
    # memory per direction from the row above and disparity.
    - {name: census_lines, count: 10, rows: 1, depth: max_width, bits: 8}
    - {name: path_costs, count: "(directions - 1) * ndisp", rows: 1, depth: max_width, bits: 8}
    - {name: path_minima, count: "directions - 1", rows: 1, depth: max_width, bits: 8}
  # xf documents one point (1080p, 64 disparities, PU 32, 4 paths, 200 MHz):
  # BRAM 205 (equal to the buffers above), DSP 141 (one adder per unit and
  # path, AddSub_DSP, plus 13), FF 11856, LUT 19102. LUT and FF are split into
  # a per-unit-and-path part and a fixed part, an assumption.
  lut: "1500 + 550 * parallel_units * directions // 4"
  ff: "1200 + 333 * parallel_units * directions // 4"
  dsp: "parallel_units * directions + 13"
