# expect: 5:14: error: timing_only: expected true or false
base: {base}
firmware: {firmware}
parameters: {clock: {set: components.hamming.clock, values: [100MHz]}}
timing_only: yes please
