# expect: 5:42: error: parameters.ii.range: need from <= to and step > 0, got 3..1 step 1
base: {base}
firmware: {firmware}
parameters:
  ii: {set: components.median.ii, range: {from: 3, to: 1}}
