# An explicit !!int tag on nothing (PyYAML's constructor indexes the empty text).
# expect: 4:18: error: '' is not a valid !!int
platform: {name: bad}
cpu: {frequency: !!int }
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
