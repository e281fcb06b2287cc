# DDR efficiency must be in (0, 1].
# expect: 6:56: error: components.ddr.efficiency: '1.5' is out of range 0..1 (0 excluded)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB, efficiency: 1.5}
