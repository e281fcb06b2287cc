# A buffer must live in a memory component: a typo, then a UART.
# expect: 10:18: error: buffers.left.memory: 'dram' is not a memory component
# expect: 11:19: error: buffers.right.memory: 'uart0' is not a memory component
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53}
buffers:
  left: {memory: dram, size: 1MiB}
  right: {memory: uart0, size: 1MiB}
