# An explicit !!float tag on text that is no number.
# expect: 4:29: error: 'abc' is not a valid !!float
platform: {name: bad}
cpu: {frequency: 1GHz, cpi: !!float abc}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
