# expect: 2:1: error: firmware: missing required key 'firmware'
base: {base}
parameters:
  ii: {set: components.median.ii, values: [1]}
