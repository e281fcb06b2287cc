# A 4 KiB UART window must start on a 4 KiB boundary.
# expect: 7:37: error: components.uart0.base: base 0xFF000100 is not aligned to 0x1000 (the 0x1000-byte region's size rounded up to a power of two, at least 4 KiB)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000100, irq: 53}
