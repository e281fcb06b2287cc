# NaN is no number a config can use (and has no JSON form).
# expect: 4:29: error: cpu.cpi: expected a finite number, got 'nan'
platform: {name: bad}
cpu: {frequency: 1GHz, cpi: .nan}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
