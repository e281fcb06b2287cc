# dma0 has no port called m_axis_mm2ss.
# expect: 11:11: error: streams[0].from: axi_dma instance 'dma0' has no stream port 'm_axis_mm2ss' (did you mean 'm_axis_mm2s'?)
platform: {name: bad}
cpu: {frequency: 1GHz}
interconnect:
  ports: {hp0: {}}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  dma0: {type: axi_dma, base: 0xA0000000, port: hp0, irq_mm2s: 121, irq_s2mm: 122}
streams:
  - from: dma0.m_axis_mm2ss
    to: dma0.s_axis_s2mm
