# The DMA's 32-bit stream feeds a mean filter that takes 8-bit pixels.
# expect: 13:9: error: streams[0].to: width mismatch: dma0.m_axis_mm2s is 32 bits, mean.s_axis is 8 bits
platform: {name: bad}
cpu: {frequency: 1GHz}
interconnect:
  ports: {hp0: {}}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  dma0: {type: axi_dma, base: 0xA0000000, port: hp0, irq_mm2s: 121, irq_s2mm: 122}
  mean: {type: mean_filter, base: 0xA0010000}
streams:
  - from: dma0.m_axis_mm2s
    to: mean.s_axis
