# The census stereo pipeline of DESIGN.md on the ZU9EG host: 640x480, 100 MHz,
# II 1, 3x3 mean -> 7x7 census (each side) -> Hamming correlation both ways over
# D = 64 -> left-right check -> 3x3 median. Firmware: sw/apps/census_stereo
# (its pipeline.h maps the instance names below to their roles).
platform:
  name: census_640x480
  description: Cortex-A53 host, DDR4, two AXI DMAs feeding the census stereo pipeline in the PL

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
  ddr: {type: ddr4, base: 0x0, size: 2GiB, transfer_rate: 2400MT/s, data_width: 64,
        efficiency: 0.8, latency: 60ns, arbitration: round_robin}
  ocm: {type: sram, base: 0xFFFC0000, size: 256KiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53, ref_clock: 100MHz}
  gic: {type: gic400, base: 0xF9010000, cpu_interface: 0xF9020000}
  # Left image in (MM2S) and the disparity map out (S2MM); 8-bit pixels on the streams.
  # length_width 23: one 640x480 frame (307200 bytes) per transfer; 2 KiB bursts
  # (256 beats, the AXI4 maximum) keep the DMA at 450 bursts per image.
  dma_left: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 100MHz, data_width: 64,
             stream_width: 8, max_burst: 256, outstanding: 4, length_width: 23,
             irq_mm2s: 121, irq_s2mm: 122}
  dma_right: {type: axi_dma, base: 0xA0010000, port: hp1, clock: 100MHz, data_width: 64,
              stream_width: 8, max_burst: 256, outstanding: 4, length_width: 23,
              irq_mm2s: 123, irq_s2mm: 124}
  mean_left: {type: mean_filter, base: 0xA0100000, clock: 100MHz, ii: 1, max_width: 640,
              max_height: 480, window: 3, irq: 125}
  mean_right: {type: mean_filter, base: 0xA0110000, clock: 100MHz, ii: 1, max_width: 640,
               max_height: 480, window: 3, irq: 126}
  census_left: {type: census_transform, base: 0xA0120000, clock: 100MHz, ii: 1, max_width: 640,
                max_height: 480, window: 7, irq: 127}
  census_right: {type: census_transform, base: 0xA0130000, clock: 100MHz, ii: 1, max_width: 640,
                 max_height: 480, window: 7, irq: 128}
  hamming: {type: hamming_correlation, base: 0xA0140000, clock: 100MHz, ii: 1, max_width: 640,
            max_height: 480, max_disparity: 64, parallel_units: 65, census_bits: 48, irq: 136}
  lr_check: {type: lr_check, base: 0xA0150000, clock: 100MHz, ii: 1, max_width: 640,
             max_height: 480, max_disparity: 64, irq: 137}
  median: {type: median_filter, base: 0xA0160000, clock: 100MHz, ii: 1, max_width: 640,
           max_height: 480, window: 3, irq: 138}

streams:
  - {from: dma_left.m_axis_mm2s, to: mean_left.s_axis, depth: 16}
  - {from: dma_right.m_axis_mm2s, to: mean_right.s_axis, depth: 16}
  - {from: mean_left.m_axis, to: census_left.s_axis, depth: 16}
  - {from: mean_right.m_axis, to: census_right.s_axis, depth: 16}
  - {from: census_left.m_axis, to: hamming.s_axis_left, depth: 16}
  - {from: census_right.m_axis, to: hamming.s_axis_right, depth: 16}
  - {from: hamming.m_axis_disp_lr, to: lr_check.s_axis_disp_lr, depth: 16}
  - {from: hamming.m_axis_disp_rl, to: lr_check.s_axis_disp_rl, depth: 16}
  - {from: lr_check.m_axis, to: median.s_axis, depth: 16}
  - {from: median.m_axis, to: dma_left.s_axis_s2mm, depth: 16}

# Frames in DDR, one 8-bit pixel per byte, sized for max_width x max_height
# (640 x 480 = 300 KiB); `stereovp run --load FILE@left`, `--dump disparity:...`.
buffers:
  left: {memory: ddr, size: 300KiB}
  right: {memory: ddr, size: 300KiB}
  disparity: {memory: ddr, size: 300KiB}
