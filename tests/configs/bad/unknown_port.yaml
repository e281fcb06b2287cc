# dma0 names an interconnect port that is not defined.
# expect: 10:16: error: components.dma0.port: unknown interconnect port 'hp1' (did you mean 'hp0'?)
platform: {name: bad}
cpu: {frequency: 1GHz}
interconnect:
  ports: {hp0: {}}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  dma0: {type: axi_dma, base: 0xA0000000, irq_mm2s: 121, irq_s2mm: 122,
         port: hp1}
