# Cadence UART as in Zynq UltraScale+ (UG1085 ch. 21, register names as UG1087 "UART").
type: cadence_uart
kind: peripheral
description: Cadence UART (UART0/UART1 of the ZynqMP PS).
params:
  base: {type: address, required: true, description: register window base}
  irq: {type: irq, required: true, description: GIC interrupt ID (SPI + 32)}
  ref_clock: {type: frequency, default: 100MHz, min: 1MHz, max: 400MHz, description: uart_ref_clk feeding the baud generator}
interrupts:
  - {name: irq, param: irq}
windows:
  - name: regs
    base: base
    size: 4KiB
    c_prefix: UART
    registers:
      - name: CR
        offset: 0x00
        reset: 0x128
        description: Control
        fields:
          - {name: RXRST, bits: 0}
          - {name: TXRST, bits: 1}
          - {name: RXEN, bits: 2}
          - {name: RXDIS, bits: 3}
          - {name: TXEN, bits: 4}
          - {name: TXDIS, bits: 5}
          - {name: RSTTO, bits: 6}
          - {name: STTBRK, bits: 7}
          - {name: STPBRK, bits: 8}
      - name: MR
        offset: 0x04
        description: Mode
        fields:
          - {name: CLKS, bits: 0}
          - {name: CHRL, bits: "2:1"}
          - {name: PAR, bits: "5:3"}
          - {name: NBSTOP, bits: "7:6"}
          - {name: CHMODE, bits: "9:8"}
      - {name: IER, offset: 0x08, access: wo, description: Interrupt enable, fields: &uart_irq_fields [{name: RXTRIG, bits: 0}, {name: RXEMPTY, bits: 1}, {name: RXFULL, bits: 2}, {name: TXEMPTY, bits: 3}, {name: TXFULL, bits: 4}, {name: RXOVR, bits: 5}]}
      - {name: IDR, offset: 0x0C, access: wo, description: Interrupt disable, fields: *uart_irq_fields}
      - {name: IMR, offset: 0x10, access: ro, description: Interrupt mask, fields: *uart_irq_fields}
      - {name: ISR, offset: 0x14, access: w1c, description: Channel interrupt status, fields: *uart_irq_fields}
      - {name: BAUDGEN, offset: 0x18, reset: 0x28B, description: Baud rate generator, fields: [{name: CD, bits: "15:0"}]}
      - {name: RXTOUT, offset: 0x1C, description: Receiver timeout, fields: [{name: RTO, bits: "7:0"}]}
      - {name: RXWM, offset: 0x20, reset: 0x20, description: Receiver FIFO trigger level, fields: [{name: RTRIG, bits: "5:0"}]}
      - {name: MODEMCR, offset: 0x24, description: Modem control, fields: [{name: DTR, bits: 0}, {name: RTS, bits: 1}, {name: FCM, bits: 5}]}
      - {name: MODEMSR, offset: 0x28, access: ro, description: Modem status}
      - name: SR
        offset: 0x2C
        access: ro
        description: Channel status
        fields:
          - {name: RXTRIG, bits: 0}
          - {name: RXEMPTY, bits: 1}
          - {name: RXFULL, bits: 2}
          - {name: TXEMPTY, bits: 3}
          - {name: TXFULL, bits: 4}
      - {name: FIFO, offset: 0x30, description: "TX/RX FIFO (write pushes TX, read pops RX)", fields: [{name: DATA, bits: "7:0"}]}
      - {name: BAUDDIV, offset: 0x34, reset: 0xF, description: Baud rate divider, fields: [{name: BDIV, bits: "7:0"}]}
      - {name: FLOWDEL, offset: 0x38, description: Flow control delay, fields: [{name: FDEL, bits: "5:0"}]}
      - {name: TXWM, offset: 0x44, reset: 0x20, description: Transmitter FIFO trigger level, fields: [{name: TTRIG, bits: "5:0"}]}
