# Xilinx AXI DMA v7.1 (PG021) in direct register mode (no scatter-gather).
# Register map and reset values: PG021 ch. 2 "Register Space" (direct register mode tables);
# the offsets of the window without a register read 0 and ignore writes (OKAY).
type: axi_dma
kind: dma
description: AXI DMA, direct register mode; MM2S reads memory into a stream, S2MM writes a stream to memory.
params:
  base: {type: address, required: true, description: register window base}
  clock: {type: frequency, default: 100MHz, min: 1MHz, max: 1GHz, description: m_axi / axis clock}
  port: {type: port, required: true, description: interconnect port its memory-mapped master uses}
  data_width: {type: int, default: 32, min: 32, max: 1024, pow2: true, description: memory-map data width (c_m_axi_mm2s_data_width)}
  stream_width: {type: int, default: data_width, min: 8, max: 1024, pow2: true, description: "AXI4-Stream tdata width (c_m_axis_mm2s_tdata_width), at most data_width"}
  max_burst: {type: int, default: 16, min: 2, max: 256, pow2: true, description: maximum burst length in beats}
  outstanding: {type: int, default: 4, min: 1, max: 64, description: bursts the master keeps in flight}
  length_width: {type: int, default: 14, min: 8, max: 26, description: width of the buffer length register (c_sg_length_width)}
  irq_mm2s: {type: irq, required: true, description: mm2s_introut GIC ID}
  irq_s2mm: {type: irq, required: true, description: s2mm_introut GIC ID}
derived:
  - {name: LENGTH_MASK, expr: "(1 << length_width) - 1", description: "bits of MM2S_LENGTH / S2MM_LENGTH this instance implements (length_width); higher bits are dropped"}
checks:
  - {key: stream_width, expr: "stream_width <= data_width", message: "stream width {stream_width} exceeds the memory-map data width {data_width} (PG021)"}
interrupts:
  - {name: mm2s, param: irq_mm2s}
  - {name: s2mm, param: irq_s2mm}
streams:
  - {name: m_axis_mm2s, dir: out, width: stream_width}
  - {name: s_axis_s2mm, dir: in, width: stream_width}
windows:
  - name: regs
    base: base
    size: 64KiB
    c_prefix: AXIDMA
    reserved: raz_wi
    registers:
      - {name: MM2S_DMACR, offset: 0x00, reset: 0x00010002, fields: &dmacr
          [{name: RS, bits: 0}, {name: RES1, bits: 1, access: ro, description: "reserved, always reads 1"}, {name: RESET, bits: 2}, {name: KEYHOLE, bits: 3}, {name: CYCLIC_BD_EN, bits: 4},
           {name: IOC_IRQEN, bits: 12}, {name: DLY_IRQEN, bits: 13}, {name: ERR_IRQEN, bits: 14},
           {name: IRQTHRESHOLD, bits: "23:16"}, {name: IRQDELAY, bits: "31:24"}]}
      - {name: MM2S_DMASR, offset: 0x04, reset: 0x1, fields: &dmasr
          [{name: HALTED, bits: 0, access: ro}, {name: IDLE, bits: 1, access: ro}, {name: SGINCLD, bits: 3, access: ro},
           {name: DMAINTERR, bits: 4, access: ro}, {name: DMASLVERR, bits: 5, access: ro}, {name: DMADECERR, bits: 6, access: ro},
           {name: SGINTERR, bits: 8, access: ro}, {name: SGSLVERR, bits: 9, access: ro}, {name: SGDECERR, bits: 10, access: ro},
           {name: IOC_IRQ, bits: 12, access: w1c}, {name: DLY_IRQ, bits: 13, access: w1c}, {name: ERR_IRQ, bits: 14, access: w1c},
           {name: IRQTHRESHOLDSTS, bits: "23:16", access: ro}, {name: IRQDELAYSTS, bits: "31:24", access: ro}]}
      - {name: MM2S_SA, offset: 0x18, description: source address (low 32 bits)}
      - {name: MM2S_SA_MSB, offset: 0x1C, description: source address (high 32 bits)}
      - {name: MM2S_LENGTH, offset: 0x28, description: "bytes to transfer; writing a non-zero length with RS set starts the transfer; an instance keeps only its SOC_<INST>_LENGTH_MASK bits", fields: &length [{name: LENGTH, bits: "25:0"}]}
      - {name: S2MM_DMACR, offset: 0x30, reset: 0x00010002, fields: *dmacr}
      - {name: S2MM_DMASR, offset: 0x34, reset: 0x1, fields: *dmasr}
      - {name: S2MM_DA, offset: 0x48, description: destination address (low 32 bits)}
      - {name: S2MM_DA_MSB, offset: 0x4C, description: destination address (high 32 bits)}
      - {name: S2MM_LENGTH, offset: 0x58, description: "buffer bytes; writing arms the channel; reads back bytes received", fields: *length}
