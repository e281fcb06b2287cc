# The cross-based support-region design with tophat of seed 003 (power-line
# detection) on the ZU9EG host: 640x480, 100 MHz; per image a pre-processing
# block (luminance, mini-census and the mini-census of a tophat with a 7-pixel
# vertical line: 20-bit records), the cross-based matcher over D = 64 with
# arms up to 15 and Pdis = 13 units per map (ii 5: 65 candidates in 5 passes),
# both maps into the refinement (consistency, high-confidence voting over the
# same regions, inpainting; 13 histogram units, ii 5). Firmware: crossb_stereo
# (sw/apps/crossb_stereo/pipeline.h maps the instance names below to their roles).
platform:
  name: crossb_640x480
  description: Cortex-A53 host, DDR4, two AXI DMAs feeding the cross-based tophat stereo pipeline in the PL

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
  dma_left: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 100MHz, data_width: 64,
             stream_width: 8, max_burst: 256, outstanding: 4, length_width: 23,
             irq_mm2s: 121, irq_s2mm: 122}
  dma_right: {type: axi_dma, base: 0xA0010000, port: hp1, clock: 100MHz, data_width: 64,
              stream_width: 8, max_burst: 256, outstanding: 4, length_width: 23,
              irq_mm2s: 123, irq_s2mm: 124}
  pre_left: {type: crossb_preprocess, base: 0xA0100000, clock: 100MHz, ii: 1, max_width: 640,
             max_height: 480, tophat_radius: 3, irq: 125}
  pre_right: {type: crossb_preprocess, base: 0xA0110000, clock: 100MHz, ii: 1, max_width: 640,
              max_height: 480, tophat_radius: 3, irq: 126}
  match: {type: crossb_matching, base: 0xA0120000, clock: 100MHz, max_width: 640, max_height: 480,
          max_arm: 15, max_disparity: 64, parallel_disparities: 13, irq: 127}
  refine: {type: crossb_refine, base: 0xA0130000, clock: 100MHz, max_width: 640, max_height: 480,
           max_arm: 15, max_disparity: 64, parallel_disparities: 13, irq: 128}

streams:
  - {from: dma_left.m_axis_mm2s, to: pre_left.s_axis, depth: 16}
  - {from: dma_right.m_axis_mm2s, to: pre_right.s_axis, depth: 16}
  - {from: pre_left.m_axis, to: match.s_axis_left, depth: 16}
  - {from: pre_right.m_axis, to: match.s_axis_right, depth: 16}
  - {from: match.m_axis_disp_left, to: refine.s_axis_disp_left, depth: 16}
  - {from: match.m_axis_disp_right, to: refine.s_axis_disp_right, depth: 16}
  - {from: refine.m_axis, to: dma_left.s_axis_s2mm, depth: 16}

# Frames in DDR, one 8-bit pixel per byte, sized for max_width x max_height
# (640 x 480 = 300 KiB); `stereovp run --load FILE@left`, `--dump disparity:...`.
buffers:
  left: {memory: ddr, size: 300KiB}
  right: {memory: ddr, size: 300KiB}
  disparity: {memory: ddr, size: 300KiB}
