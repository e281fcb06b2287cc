# Addresses are unsigned: soc.h would get 0x-1000u.
# expect: 7:37: error: components.uart0.base: '-4096' is out of range 0..0xFFFFFFFFFFFFFFFF (an unsigned 64-bit value)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: -0x1000, irq: 53}
