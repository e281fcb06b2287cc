# max_disparity must be an integer, not a word.
# expect: 7:70: error: components.corr.max_disparity: expected an integer, got 'sixty-four'
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  corr: {type: hamming_correlation, base: 0xA0000000, max_disparity: sixty-four}
