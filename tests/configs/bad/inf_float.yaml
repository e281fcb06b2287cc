# Neither is infinity (within the range check it would compare as out of range only by luck).
# expect: 6:56: error: components.ddr.efficiency: expected a finite number, got '-inf'
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB, efficiency: -.inf}
