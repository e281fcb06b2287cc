# An explicit !!int tag on text that is no integer.
# expect: 4:18: error: 'fast' is not a valid !!int
platform: {name: bad}
cpu: {frequency: !!int fast}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
