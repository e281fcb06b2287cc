# The stack must live in a memory component, not in a UART.
# expect: 4:35: error: cpu.stack_top: 'uart0' is not a memory component
platform: {name: bad}
cpu: {frequency: 1GHz, stack_top: uart0}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53}
