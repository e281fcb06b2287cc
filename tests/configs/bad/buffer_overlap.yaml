# Two buffers with fixed bases may not share bytes.
# expect: 9:42: error: buffers.right.base: buffer right [0x100FF000, 0x101FF000) overlaps buffer left [0x10000000, 0x10100000)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
buffers:
  left: {memory: ddr, size: 1MiB, base: 0x10000000}
  right: {memory: ddr, size: 1MiB, base: 0x100FF000}
