# A stream must go from an out port to an in port; here it is reversed.
# expect: 12:11: error: streams[0].from: direction mismatch: dma0.s_axis_s2mm is an 'in' port, a stream source must be an 'out' port
# expect: 13:9: error: streams[0].to: direction mismatch: dma0.m_axis_mm2s is an 'out' port, a stream destination must be an 'in' port
platform: {name: bad}
cpu: {frequency: 1GHz}
interconnect:
  ports: {hp0: {}}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  dma0: {type: axi_dma, base: 0xA0000000, port: hp0, irq_mm2s: 121, irq_s2mm: 122}
streams:
  - from: dma0.s_axis_s2mm
    to: dma0.m_axis_mm2s
