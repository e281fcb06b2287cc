# expect: 5:7: error: parameters.ii: give exactly one of values, range, uniform
base: {base}
firmware: {firmware}
parameters:
  ii: {set: components.median.ii, values: [1], range: {from: 1, to: 2}}
