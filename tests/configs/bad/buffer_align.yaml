# `align` is a power of two.
# expect: 8:43: error: buffers.frame.align: '3000' must be a power of two
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
buffers:
  frame: {memory: ddr, size: 4KiB, align: 3000}
