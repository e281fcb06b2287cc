# The correlation searches 0..80 but the left-right check was built for 0..64:
# its invalid value 65 would be a valid disparity and 66..80 would be cut.
# expect: 12:37: error: streams[0].to: corr.m_axis_disp_lr carries max_disparity 80 but lrc.s_axis_disp_lr expects 64
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  corr: {type: hamming_correlation, base: 0xA0000000, max_disparity: 80, parallel_units: 81,
         census_bits: 48}
  lrc: {type: lr_check, base: 0xA0010000, max_disparity: 64}
streams:
  - {from: corr.m_axis_disp_lr, to: lrc.s_axis_disp_lr}
