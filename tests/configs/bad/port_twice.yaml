# The DMA's S2MM input is fed by two streams.
# expect: 13:34: error: streams[1].to: port dma0.s_axis_s2mm is already connected by streams[0]
platform: {name: bad}
cpu: {frequency: 1GHz}
interconnect:
  ports: {hp0: {}}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  dma0: {type: axi_dma, base: 0xA0000000, port: hp0, irq_mm2s: 121, irq_s2mm: 122}
  dma1: {type: axi_dma, base: 0xA0010000, port: hp0, irq_mm2s: 123, irq_s2mm: 124}
streams:
  - {from: dma0.m_axis_mm2s, to: dma0.s_axis_s2mm}
  - {from: dma1.m_axis_mm2s, to: dma0.s_axis_s2mm}
