# !!bool takes true/false/yes/no/on/off, not 'maybe'.
# expect: 4:18: error: 'maybe' is not a valid !!bool
platform: {name: bad}
cpu: {frequency: !!bool maybe}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
