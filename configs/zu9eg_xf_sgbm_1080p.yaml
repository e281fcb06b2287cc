# The thesis system (its chapter 6) with SemiGlobalBM: XfOpenCV on a
# Zynq UltraScale+ ZU9EG (Trenz TE0808-04-09EG), 1920x1080 frames, 160
# disparities, 80 parallel units, the PL at 150 MHz, pipelined as the
# thesis's final design (sw/apps/xf_stereo):
#   at start  rectmap (InitUndistortRectifyMapInverse) writes both cameras' maps
#   per frame remap_l, remap_r rectify the pair into one half of rect_*0/1
#             while sgbm (SemiGlobalBM, 4 paths) matches the half of the frame before.
# One AXI DMA per stream end, as SDSoC gives each xf::Mat argument a data
# mover: images and maps in, rectified images out and back in, disparities out.
# Choices the thesis does not state: the A53 at 1.2 GHz, DDR4-2400 64-bit
# (the TE0808's 4 GB; the low 2 GiB mapped here), the HP ports 128-bit in
# the PL clock, remap WIN_ROWS 64, bilinear, SGBM with xf's 4 paths (P1 20,
# P2 40 from the firmware), the rectify_map block with 8 coefficients (its
# camera's k6).
platform:
  name: zu9eg_xf_sgbm_1080p
  description: ZU9EG, XfOpenCV rectification (rectify_map + two remap) and SemiGlobalBM, 1080p, 160 disparities, PU 80, 150 MHz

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
  # S_AXI_HP0..3_FPD, 128-bit, clocked by the PL's 150 MHz.
  ports:
    hp0: {data_width: 128, clock: 150MHz, address_cycles: 1, priority: 0}
    hp1: {data_width: 128, clock: 150MHz, address_cycles: 1, priority: 0}
    hp2: {data_width: 128, clock: 150MHz, address_cycles: 1, priority: 0}
    hp3: {data_width: 128, clock: 150MHz, address_cycles: 1, priority: 0}
  stats_window: 100us

components:
  ddr: {type: ddr4, base: 0x0, size: 2GiB, transfer_rate: 2400MT/s, data_width: 64,
        efficiency: 0.8, latency: 60ns, arbitration: round_robin}
  ocm: {type: sram, base: 0xFFFC0000, size: 256KiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53, ref_clock: 100MHz}
  gic: {type: gic400, base: 0xF9010000, cpu_interface: 0xF9020000}
  # Interrupts: the PL-to-PS lines 121-128 and 136-143, then free SPIs (a board
  # would gather the rest in an AXI interrupt controller).
  dma_left: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 150MHz, data_width: 128, stream_width: 8,
             max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 121, irq_s2mm: 122}
  dma_right: {type: axi_dma, base: 0xA0010000, port: hp0, clock: 150MHz, data_width: 128, stream_width: 8,
              max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 123, irq_s2mm: 124}
  dma_mapx_l: {type: axi_dma, base: 0xA0020000, port: hp1, clock: 150MHz, data_width: 128, stream_width: 32,
               max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 125, irq_s2mm: 126}
  dma_mapy_l: {type: axi_dma, base: 0xA0030000, port: hp1, clock: 150MHz, data_width: 128, stream_width: 32,
               max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 127, irq_s2mm: 128}
  dma_mapx_r: {type: axi_dma, base: 0xA0040000, port: hp2, clock: 150MHz, data_width: 128, stream_width: 32,
               max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 136, irq_s2mm: 137}
  dma_mapy_r: {type: axi_dma, base: 0xA0050000, port: hp2, clock: 150MHz, data_width: 128, stream_width: 32,
               max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 138, irq_s2mm: 139}
  dma_match_l: {type: axi_dma, base: 0xA0060000, port: hp3, clock: 150MHz, data_width: 128, stream_width: 8,
                max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 140, irq_s2mm: 141}
  dma_match_r: {type: axi_dma, base: 0xA0070000, port: hp3, clock: 150MHz, data_width: 128, stream_width: 8,
                max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 142, irq_s2mm: 143}
  dma_disp: {type: axi_dma, base: 0xA0080000, port: hp3, clock: 150MHz, data_width: 128, stream_width: 8,
             max_burst: 256, outstanding: 4, length_width: 24, irq_mm2s: 144, irq_s2mm: 145}
  rectmap: {type: rectify_map, base: 0xA0100000, clock: 150MHz, max_width: 1920, max_height: 1200, dist_coeffs: 8}
  remap_l: {type: remap, base: 0xA0110000, clock: 150MHz, max_width: 1920, max_height: 1200, interpolation: 1,
            win_rows: 64}
  remap_r: {type: remap, base: 0xA0120000, clock: 150MHz, max_width: 1920, max_height: 1200, interpolation: 1,
            win_rows: 64}
  sgbm: {type: sgbm, base: 0xA0130000, clock: 150MHz, max_width: 1920, max_height: 1200, ndisp: 160,
         parallel_units: 80, directions: 4}

streams:
  - {from: rectmap.m_axis_mapx, to: dma_mapx_l.s_axis_s2mm, depth: 16}
  - {from: rectmap.m_axis_mapy, to: dma_mapy_l.s_axis_s2mm, depth: 16}
  - {from: dma_left.m_axis_mm2s, to: remap_l.s_axis, depth: 16}
  - {from: dma_mapx_l.m_axis_mm2s, to: remap_l.s_axis_mapx, depth: 16}
  - {from: dma_mapy_l.m_axis_mm2s, to: remap_l.s_axis_mapy, depth: 16}
  - {from: remap_l.m_axis, to: dma_left.s_axis_s2mm, depth: 16}
  - {from: dma_right.m_axis_mm2s, to: remap_r.s_axis, depth: 16}
  - {from: dma_mapx_r.m_axis_mm2s, to: remap_r.s_axis_mapx, depth: 16}
  - {from: dma_mapy_r.m_axis_mm2s, to: remap_r.s_axis_mapy, depth: 16}
  - {from: remap_r.m_axis, to: dma_right.s_axis_s2mm, depth: 16}
  - {from: dma_match_l.m_axis_mm2s, to: sgbm.s_axis_left, depth: 16}
  - {from: dma_match_r.m_axis_mm2s, to: sgbm.s_axis_right, depth: 16}
  - {from: sgbm.m_axis_disp, to: dma_disp.s_axis_s2mm, depth: 16}

# Sized for 1920x1200 (Aloe's 1282x1110 fits too): 8-bit images, float32 maps,
# 8-bit disparities; the rectified pair double buffered.
buffers:
  calib: {memory: ddr, size: 4KiB}
  left: {memory: ddr, size: 2250KiB}
  right: {memory: ddr, size: 2250KiB}
  mapx_l: {memory: ddr, size: 9000KiB}
  mapy_l: {memory: ddr, size: 9000KiB}
  mapx_r: {memory: ddr, size: 9000KiB}
  mapy_r: {memory: ddr, size: 9000KiB}
  rect_l0: {memory: ddr, size: 2250KiB}
  rect_l1: {memory: ddr, size: 2250KiB}
  rect_r0: {memory: ddr, size: 2250KiB}
  rect_r1: {memory: ddr, size: 2250KiB}
  disparity: {memory: ddr, size: 2250KiB}
