# A fixed base must honour the buffer's alignment (4 KiB unless `align` says otherwise).
# expect: 9:42: error: buffers.frame.base: base 0x10000800 is not aligned to 0x1000 (align)
# expect: 10:42: error: buffers.lines.base: base 0x20001000 is not aligned to 0x10000 (align)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
buffers:
  frame: {memory: ddr, size: 1MiB, base: 0x10000800}
  lines: {memory: ddr, size: 4KiB, base: 0x20001000, align: 64KiB}
