# cpi must be a number, not a word.
# expect: 6:8: error: cpu.cpi: expected a number, got 'fast'
platform: {name: bad}
cpu:
  frequency: 1GHz
  cpi: fast
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
