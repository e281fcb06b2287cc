# The cross-based support-region design with tophat of seed 003 fed by two cameras instead of
# DMAs (seed 003's system: camera-link cameras, a cross-clock FIFO into the PL clock, then the
# stereo modules): each camera sends 640x480 8-bit grey at a 20 MHz pixel clock (160 clocks of
# horizontal and 45 lines of vertical blanking: at most 47.6 fps) at 30 fps, through a
# 64-pixel cross-clock FIFO into its 100 MHz pre-processing block. The blocks are those of
# configs/crossb_640x480.yaml; only the disparity map goes to DDR (S2MM). Firmware:
# crossb_camera (sw/apps/crossb_camera/pipeline.h maps the instance names below to their roles).
platform:
  name: crossb_camera_640x480
  description: Cortex-A53 host, DDR4, two cameras feeding the cross-based tophat stereo pipeline in the PL, one AXI DMA writing its disparity map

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
  # The cameras (Aloe from Debian's opencv-doc, resized to 640x480 as the DMA-fed demo loads it):
  # their streams below are the cross-clock FIFOs.
  cam_left: {type: camera_input, base: 0xA0200000, clock: 20MHz, width: 640, height: 480, h_blank: 160,
             v_blank: 45, frame_rate: 30, frames: /usr/share/doc/opencv-doc/examples/data/aloeL.jpg}
  cam_right: {type: camera_input, base: 0xA0210000, clock: 20MHz, width: 640, height: 480, h_blank: 160,
              v_blank: 45, frame_rate: 30, frames: /usr/share/doc/opencv-doc/examples/data/aloeR.jpg}
  # The disparity map out (S2MM only); 8-bit pixels on the stream.
  dma_out: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 100MHz, data_width: 64,
            stream_width: 8, max_burst: 256, outstanding: 4, length_width: 23,
            irq_mm2s: 121, irq_s2mm: 122}
  pre_left: {type: crossb_preprocess, base: 0xA0100000, clock: 100MHz, ii: 1, max_width: 640,
             max_height: 480, tophat_radius: 3, irq: 125}
  pre_right: {type: crossb_preprocess, base: 0xA0110000, clock: 100MHz, ii: 1, max_width: 640,
              max_height: 480, tophat_radius: 3, irq: 126}
  match: {type: crossb_matching, base: 0xA0120000, clock: 100MHz, max_width: 640, max_height: 480,
          max_arm: 15, max_disparity: 64, parallel_disparities: 13, irq: 127}
  refine: {type: crossb_refine, base: 0xA0130000, clock: 100MHz, max_width: 640, max_height: 480,
           max_arm: 15, max_disparity: 64, parallel_disparities: 13, irq: 128}

streams:
  - {from: cam_left.m_axis, to: pre_left.s_axis, depth: 64}
  - {from: cam_right.m_axis, to: pre_right.s_axis, depth: 64}
  - {from: pre_left.m_axis, to: match.s_axis_left, depth: 16}
  - {from: pre_right.m_axis, to: match.s_axis_right, depth: 16}
  - {from: match.m_axis_disp_left, to: refine.s_axis_disp_left, depth: 16}
  - {from: match.m_axis_disp_right, to: refine.s_axis_disp_right, depth: 16}
  - {from: refine.m_axis, to: dma_out.s_axis_s2mm, depth: 16}

# The disparity map in DDR, one 8-bit pixel per byte (640 x 480 = 300 KiB);
# `stereovp run ... --dump disparity:640x480:png8@d.png`.
buffers:
  disparity: {memory: ddr, size: 300KiB}
