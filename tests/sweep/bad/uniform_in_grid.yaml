# expect: 6:14: error: parameters.eff.uniform: a distribution needs design random or lhs (a grid needs values or range)
base: {base}
firmware: {firmware}
parameters:
  eff:
    uniform: [0.5, 0.9]
    set: components.ddr.efficiency
