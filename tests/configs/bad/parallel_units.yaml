# 16 parallel units cannot split the 65 candidates 0..64.
# expect: 8:26: error: components.corr.parallel_units: parallel_units 16 does not divide the 65 disparity candidates (max_disparity + 1)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  corr: {type: hamming_correlation, base: 0xA0000000, max_disparity: 64, ii: 8,
         parallel_units: 16}
