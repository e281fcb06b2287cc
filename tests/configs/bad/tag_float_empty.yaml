# An explicit !!float tag on empty text.
# expect: 4:18: error: '' is not a valid !!float
platform: {name: bad}
cpu: {frequency: !!float ""}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
