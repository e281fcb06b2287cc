# A DVS pair whose AER words two AXI DMAs (S2MM, 64-bit streams) write to DDR:
# the event source's integration tests (tests/integration/test_dvs_stereo.py,
# `stereovp record-events`). A small random-dot stereogram, 64 x 48, 30 ms.
platform: {name: dvs_capture, description: DVS event pair captured to DDR by two DMAs}
cpu: {frequency: 1.2GHz}
interconnect:
  ports:
    hp0: {data_width: 128, clock: 250MHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 2GiB}
  dvs: {type: dvs_stereo, base: 0xA0200000, width: 64, height: 48, seed: 7, duration: 30ms, readout_rate: 1000000}
  dma_left: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 100MHz, data_width: 64,
             stream_width: 64, irq_mm2s: 121, irq_s2mm: 122}
  dma_right: {type: axi_dma, base: 0xA0010000, port: hp0, clock: 100MHz, data_width: 64,
              stream_width: 64, irq_mm2s: 123, irq_s2mm: 124}
streams:
  - {from: dvs.m_axis_left, to: dma_left.s_axis_s2mm, depth: 64}
  - {from: dvs.m_axis_right, to: dma_right.s_axis_s2mm, depth: 64}
buffers:
  events_left: {memory: ddr, size: 1MiB}
  events_right: {memory: ddr, size: 1MiB}
