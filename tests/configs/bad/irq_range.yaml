# Device interrupts are GIC-400 SPIs, IDs 32..191; 200 does not exist.
# expect: 7:54: error: components.uart0.irq: '200' is out of range 32..191
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 200}
