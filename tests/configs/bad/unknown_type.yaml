# There is no 'ddr5' model type.
# expect: 6:15: error: components.ddr.type: unknown component type 'ddr5' (did you mean 'ddr4'?)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr5, base: 0x0, size: 1GiB}
