# Two AXI DMA engines on different HP ports into one DDR (sw/apps/dma_contention).
# The DDR is slowed (DDR4-1600 at 50% efficiency: 6.4 GB/s sustained) so that
# the two engines, each looping back 4 GB/s of reads and 4 GB/s of writes at
# 128 bits x 250 MHz, saturate it: contention shows as wait time at `ddr`.
platform:
  name: zu9eg_contention
  description: Cortex-A53 host, DDR4, two AXI DMAs on HP0 and HP1 contending for the DDR

cpu:
  type: cortex-a53
  frequency: 1.2GHz
  cpi: 1.0
  quantum: 1us
  timer_frequency: 100MHz
  timer_irq: 30
  stack_top: ddr

interconnect:
  mmio_latency: 40ns
  ports:
    hp0: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 0}
    hp1: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 1}
  stats_window: 10us

components:
  ddr:
    type: ddr4
    base: 0x0
    size: 2GiB
    transfer_rate: 1600MT/s
    data_width: 64
    efficiency: 0.5
    latency: 60ns
    arbitration: round_robin  # try `priority`: hp0 (priority 0) then gets its full demand
  ocm:
    type: sram
    base: 0xFFFC0000
    size: 256KiB
  uart0:
    type: cadence_uart
    base: 0xFF000000
    irq: 53
    ref_clock: 100MHz
  gic:
    type: gic400
    base: 0xF9010000
    cpu_interface: 0xF9020000
  dma0:
    type: axi_dma
    base: 0xA0000000
    port: hp0
    clock: 250MHz
    data_width: 128
    max_burst: 256
    outstanding: 4
    length_width: 26
    irq_mm2s: 121
    irq_s2mm: 122
  dma1:
    type: axi_dma
    base: 0xA0010000
    port: hp1
    clock: 250MHz
    data_width: 128
    max_burst: 256
    outstanding: 4
    length_width: 26
    irq_mm2s: 123
    irq_s2mm: 124

streams:
  - {from: dma0.m_axis_mm2s, to: dma0.s_axis_s2mm, depth: 16}
  - {from: dma1.m_axis_mm2s, to: dma1.s_axis_s2mm, depth: 16}

# Each engine's source and destination (sw/apps/dma_contention): up to 16 MiB per transfer.
buffers:
  dma0_src: {memory: ddr, size: 16MiB}
  dma0_dst: {memory: ddr, size: 16MiB}
  dma1_src: {memory: ddr, size: 16MiB}
  dma1_dst: {memory: ddr, size: 16MiB}
