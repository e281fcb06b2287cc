# Default stereovp platform: a Zynq UltraScale+ ZU9EG-like SoC.
# Addresses and interrupt IDs follow the ZynqMP TRM (UG1085) so that firmware
# written against this file would also make sense on the board.
platform:
  name: zu9eg
  description: Cortex-A53 host, DDR4, OCM, UART0, GIC-400, APU and system counter control, one AXI DMA in the PL

cpu:
  type: cortex-a53
  frequency: 1.2GHz
  cpi: 1.0
  quantum: 1us
  timer_frequency: 100MHz # CNTFRQ_EL0 of the ARM generic timer
  timer_irq: 30           # non-secure physical timer PPI
  stack_top: ddr          # region whose end the firmware's linker script uses

interconnect:
  # Control path from the CPU to every register slave (LPD/FPD switches).
  mmio_latency: 40ns
  # HP ports from the PL into the DDR controller (S_AXI_HP0..3_FPD).
  ports:
    hp0: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 0}
    hp1: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 1}
    hp2: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 2}
    hp3: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 3}
  stats_window: 10us

components:
  ddr:
    type: ddr4
    base: 0x0
    size: 2GiB
    transfer_rate: 2400MT/s
    data_width: 64
    efficiency: 0.8
    latency: 60ns
    arbitration: round_robin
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
    data_width: 64
    max_burst: 256
    outstanding: 4
    length_width: 26
    irq_mm2s: 121
    irq_s2mm: 122
  apu:                    # APU control: RVBAR, PWRCTL (the standalone BSP's EL3 start-up)
    type: zynqmp_apu
    base: 0xFD5C0000
  scntrs:                 # system counter control (the standalone BSP checks it is enabled)
    type: zynqmp_iou_scntrs
    base: 0xFF260000

streams:
  # MM2S of dma0 looped back into its S2MM (the dma_loopback firmware).
  - {from: dma0.m_axis_mm2s, to: dma0.s_axis_s2mm, depth: 16}

# The dma_loopback firmware's source and destination: up to 16 MiB per transfer.
buffers:
  src: {memory: ddr, size: 16MiB}
  dst: {memory: ddr, size: 16MiB}
