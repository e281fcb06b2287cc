# expect: 5:1: error: designs: unknown key 'designs' (did you mean 'design'?)
base: {base}
firmware: {firmware}
parameters: {clock: {set: components.hamming.clock, values: [100MHz]}}
designs: grid
