# Two devices on interrupt 53.
# expect: 8:54: error: components.uart1.irq: interrupt 53 is already used by uart0.irq
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53}
  uart1: {type: cadence_uart, base: 0xFF010000, irq: 53}
