# A fixed base must keep the whole buffer inside its memory.
# expect: 8:42: error: buffers.frame.base: buffer frame [0x3FE00000, 0x40200000) is outside ddr [0x0, 0x40000000)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
buffers:
  frame: {memory: ddr, size: 4MiB, base: 0x3FE00000}
