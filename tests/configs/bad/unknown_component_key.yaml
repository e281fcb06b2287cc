# A UART has no 'baud' parameter (ref_clock is meant).
# expect: 7:58: error: components.uart0.ref_clok: unknown key 'ref_clok' for type cadence_uart (did you mean 'ref_clock'?)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53, ref_clok: 100MHz}
