# Hamming-distance correlation with winner-take-all, left-to-right and right-to-left.
type: hamming_correlation
kind: hls
c_prefix: HAMMING
description: >-
  Compares each left census code with the right codes at disparities 0..max_disparity
  (and the reverse); emits the winner-take-all disparity of both directions.
  parallel_units Hamming units evaluate the max_disparity+1 candidates, so they
  must divide max_disparity+1 and a pixel takes (max_disparity+1)/parallel_units cycles.
params:
  max_disparity: {type: int, default: 64, min: 1, max: 254, description: largest disparity D searched (candidates 0..D)}
  parallel_units: {type: int, default: "max_disparity + 1", min: 1, max: 255, description: Hamming units working in parallel}
  census_bits: {type: int, default: 48, min: 8, max: 64, description: valid bits of the census code}
checks:
  - {key: parallel_units, expr: "(max_disparity + 1) % parallel_units == 0", message: "parallel_units {parallel_units} does not divide the {max_disparity + 1} disparity candidates (max_disparity + 1)"}
  - {key: ii, expr: "ii >= (max_disparity + 1) // parallel_units", message: "ii {ii} is below the {(max_disparity + 1) // parallel_units} cycles per pixel that {parallel_units} parallel units need"}
registers:
  - {name: MAX_DISPARITY, reset: max_disparity, fields: [{name: VALUE, bits: "7:0"}],
     description: "largest disparity d searched at run time (candidates 0..d), at most max_disparity; a larger value searches max_disparity. Timing stays that of max_disparity"}
streams:
  - {name: s_axis_left, dir: in, width: 64, carries: {census_bits: census_bits}}
  - {name: s_axis_right, dir: in, width: 64, carries: {census_bits: census_bits}}
  - {name: m_axis_disp_lr, dir: out, width: 8, carries: {max_disparity: max_disparity}, max_value: max_disparity}
  - {name: m_axis_disp_rl, dir: out, width: 8, carries: {max_disparity: max_disparity}, max_value: max_disparity}
latency: "max_disparity + 1 + clog2(census_bits) + 2"
resources:
  # Code history of the right image: max_disparity+1 codes in registers, no BRAM.
  # Calibrated against Yosys synth_xilinx -family xcup (bench/rtl_resources.py,
  # docs/PERFORMANCE.md "Resource estimates against Yosys"), where the RTL has one
  # unit per candidate (parallel_units = max_disparity + 1): the split between the
  # per-unit and per-candidate terms follows the structure, synthesis cannot
  # separate them. LUT: the shell (450, from the lr_check's), per unit the XOR, the
  # popcount adder tree and the left-to-right minimum's compare and select (3.2 per
  # census bit, fitted), per candidate the right-to-left systolic compare and
  # select (16, fitted). Two grid points fix both constants: not validated beyond.
  lut: "450 + parallel_units * (16 * census_bits // 5) + (max_disparity + 1) * 16"
  # FF: per candidate the right-code history (census_bits) and the systolic
  # accumulator's 15-bit key, per unit the registered 15-bit key (structural), plus
  # the shell and the delay lines (227, fitted).
  ff: "227 + (max_disparity + 1) * (census_bits + 15) + parallel_units * 15"
  # DSP48E2: WIDTH x HEIGHT (frame size).
  dsp: "1"
rtl_datapath: hamming_correlation
