# expect: 7:5: error: constraints[0]: unknown name 'clk' (did you mean 'clock'?)
base: {base}
firmware: {firmware}
parameters:
  clock: {set: "components.*.clock", values: [100MHz, 200MHz]}
constraints:
  - "clk > 100000000"
