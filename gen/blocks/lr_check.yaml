# Left-right consistency check: |D_LR(x) - D_RL(x - D_LR(x))| < DELTA keeps D_LR.
type: lr_check
kind: hls
c_prefix: LRCHECK
description: >-
  Left-right validation; a pixel whose two disparities differ by DELTA or more
  becomes invalid = d + 1, d the run-time MAX_DISPARITY (max_disparity at reset).
params:
  max_disparity: {type: int, default: 64, min: 1, max: 255, description: "largest disparity D; invalid pixels read D+1"}
  disparity_bits: {type: int, default: 8, min: 8, max: 8, description: bits per disparity on the streams}
checks:
  - {key: max_disparity, expr: "max_disparity + 1 < (1 << disparity_bits)", message: "invalid value {max_disparity + 1} does not fit {disparity_bits} output bits"}
registers:
  - {name: DELTA, reset: 1, description: "threshold: |D_LR - D_RL| < DELTA is consistent", fields: [{name: VALUE, bits: "7:0"}]}
  - {name: MAX_DISPARITY, reset: max_disparity, fields: [{name: VALUE, bits: "7:0"}],
     description: "largest disparity d at run time: inputs above d and failed checks read d+1; at most max_disparity (a larger value acts as max_disparity)"}
streams:
  - {name: s_axis_disp_lr, dir: in, width: 8, carries: {max_disparity: max_disparity}}
  - {name: s_axis_disp_rl, dir: in, width: 8, carries: {max_disparity: max_disparity}}
  - {name: m_axis, dir: out, width: 8, carries: {max_disparity: max_disparity}}
latency: "max_disparity + 3"
resources:
  # The right-to-left line is delayed max_disparity+1 pixels: a shift register, no BRAM.
  # Calibrated against Yosys synth_xilinx -family xcup (bench/rtl_resources.py,
  # docs/PERFORMANCE.md "Resource estimates against Yosys"). LUT: the shell and the
  # check (410, fitted), the D_RL(x - D_LR) select, an (max_disparity+1):1 mux per
  # bit (3.27 LUT per disparity, fitted), and the output delay of max_disparity+1
  # stages as one SRLC32E per output bit per 32 stages (structural).
  lut: "410 + 327 * (max_disparity + 1) // 100 + disparity_bits * ceil((max_disparity + 1) / 32)"
  # FF: the D_RL history (disparity_bits per disparity) and the output delay's valid
  # bit per stage (structural), plus the shell (309, fitted).
  ff: "309 + (disparity_bits + 1) * (max_disparity + 1)"
  # DSP48E2: WIDTH x HEIGHT (frame size).
  dsp: "1"
rtl_datapath: lr_check
