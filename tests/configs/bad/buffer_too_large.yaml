# A buffer larger than its memory, and buffers that together do not fit.
# expect: 10:29: error: buffers.huge.size: 2GiB does not fit ddr (1GiB)
# expect: 11:26: error: buffers.a.size: no free 0x1000-aligned span of 192KiB left in ocm [0xFFFC0000, 0x100000000) for buffer a
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  ocm: {type: sram, base: 0xFFFC0000, size: 256KiB}
buffers:
  huge: {memory: ddr, size: 2GiB}
  a: {memory: ocm, size: 192KiB}
  b: {memory: ocm, size: 128KiB}
