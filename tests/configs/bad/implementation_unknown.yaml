# A block runs as its TLM model or its Verilated RTL, nothing else.
# expect: 7:79: error: components.mean.implementation: expected one of tlm, rtl, got 'verilog'
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  mean: {type: mean_filter, base: 0xA0000000, max_width: 640, implementation: verilog}
