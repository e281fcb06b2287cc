# expect: 4:9: error: design: expected one of grid, random, lhs, got 'lhc'
base: {base}
firmware: {firmware}
design: lhc
parameters: {clock: {set: components.hamming.clock, values: [100MHz]}}
