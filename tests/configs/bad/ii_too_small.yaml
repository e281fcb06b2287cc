# 5 parallel units need 13 cycles per pixel for 65 candidates, but ii is 1.
# expect: 7:9: error: components.corr.ii: ii 1 is below the 13 cycles per pixel that 5 parallel units need
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  corr: {type: hamming_correlation, base: 0xA0000000, max_disparity: 64, parallel_units: 5}
