# The DDR has no size.
# expect: 6:8: error: components.ddr.size: missing required key 'size'
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0}
