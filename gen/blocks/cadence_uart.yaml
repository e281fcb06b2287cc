# Cadence UART as in Zynq UltraScale+ (UG1085 ch. 21, register names as UG1087 "UART").
# Every register the vendor's XUartPs driver touches, with UG1087's reset values and access modes.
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
          - {name: CCLK, bits: 10}
          - {name: WSIZE, bits: "13:12"}
      - {name: IER, offset: 0x08, access: wo, description: Interrupt enable, fields: &uart_irq_fields [{name: RXTRIG, bits: 0}, {name: RXEMPTY, bits: 1}, {name: RXFULL, bits: 2}, {name: TXEMPTY, bits: 3}, {name: TXFULL, bits: 4}, {name: RXOVR, bits: 5}, {name: FRAME, bits: 6}, {name: PARE, bits: 7}, {name: TIMEOUT, bits: 8}, {name: DMSI, bits: 9}, {name: TTRIG, bits: 10}, {name: TNFUL, bits: 11}, {name: TOVR, bits: 12}, {name: RBRK, bits: 13}]}
      - {name: IDR, offset: 0x0C, access: wo, description: Interrupt disable, fields: *uart_irq_fields}
      - {name: IMR, offset: 0x10, access: ro, description: Interrupt mask, fields: *uart_irq_fields}
      - {name: ISR, offset: 0x14, access: w1c, description: Channel interrupt status, fields: *uart_irq_fields}
      - {name: BAUDGEN, offset: 0x18, reset: 0x28B, description: Baud rate generator, fields: [{name: CD, bits: "15:0"}]}
      - {name: RXTOUT, offset: 0x1C, description: Receiver timeout, fields: [{name: RTO, bits: "7:0"}]}
      - {name: RXWM, offset: 0x20, reset: 0x20, description: Receiver FIFO trigger level, fields: [{name: RTRIG, bits: "5:0"}]}
      - {name: MODEMCR, offset: 0x24, description: Modem control, fields: [{name: DTR, bits: 0}, {name: RTS, bits: 1}, {name: FCM, bits: 5}]}
      - {name: MODEMSR, offset: 0x28, access: ro, description: Modem status (no modem lines are connected),
         fields: [{name: DCTS, bits: 0}, {name: DDSR, bits: 1}, {name: TERI, bits: 2}, {name: DDCD, bits: 3},
                  {name: CTS, bits: 4}, {name: DSR, bits: 5}, {name: RI, bits: 6}, {name: DCD, bits: 7}, {name: FCMS, bits: 8}]}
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
          - {name: RACTIVE, bits: 10}
          - {name: TACTIVE, bits: 11}
          - {name: FDELT, bits: 12}
          - {name: TTRIG, bits: 13}
          - {name: TNFUL, bits: 14}
      - {name: FIFO, offset: 0x30, description: "TX/RX FIFO (write pushes TX, read pops RX)", fields: [{name: DATA, bits: "7:0"}]}
      - {name: BAUDDIV, offset: 0x34, reset: 0xF, description: Baud rate divider, fields: [{name: BDIV, bits: "7:0"}]}
      - {name: FLOWDEL, offset: 0x38, description: Flow control delay, fields: [{name: FDEL, bits: "5:0"}]}
      - {name: TXWM, offset: 0x44, reset: 0x20, description: Transmitter FIFO trigger level, fields: [{name: TTRIG, bits: "5:0"}]}
      - {name: RXBS, offset: 0x48, access: ro, description: "RX FIFO byte status (parity, framing, break per byte); nothing is received",
         fields: [{name: BYTE0_PAR, bits: 0}, {name: BYTE0_FRM, bits: 1}, {name: BYTE0_BRK, bits: 2},
                  {name: BYTE1_PAR, bits: 3}, {name: BYTE1_FRM, bits: 4}, {name: BYTE1_BRK, bits: 5},
                  {name: BYTE2_PAR, bits: 6}, {name: BYTE2_FRM, bits: 7}, {name: BYTE2_BRK, bits: 8},
                  {name: BYTE3_PAR, bits: 9}, {name: BYTE3_FRM, bits: 10}, {name: BYTE3_BRK, bits: 11}]}
