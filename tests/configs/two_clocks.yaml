# The small census pipeline on two clocks, for the generator's RTL tests: the
# DMAs and the mean filters at 100 MHz, the census, correlation, check and
# median at 150 MHz. Streams cross the domains both ways (mean -> census,
# median -> dma0) through asynchronous FIFOs; depth 10 is rounded up to 16,
# depth 0 within a domain is a wire.
platform: {name: two_clocks, description: gen RTL test SoC with two PL clock domains}
cpu: {frequency: 1.2GHz}
interconnect:
  ports:
    hp0: {data_width: 128, clock: 250MHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 2GiB}
  dma0: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 100MHz, data_width: 64,
         stream_width: 8, irq_mm2s: 121, irq_s2mm: 122}
  dma1: {type: axi_dma, base: 0xA0010000, port: hp0, clock: 100MHz, data_width: 64,
         stream_width: 8, irq_mm2s: 123, irq_s2mm: 124}
  mean_l: {type: mean_filter, base: 0xA0100000, clock: 100MHz, max_width: 64, max_height: 32, irq: 125}
  mean_r: {type: mean_filter, base: 0xA0110000, clock: 100MHz, max_width: 64, max_height: 32}
  census_l: {type: census_transform, base: 0xA0120000, clock: 150MHz, max_width: 64, max_height: 32, window: 5}
  census_r: {type: census_transform, base: 0xA0130000, clock: 150MHz, max_width: 64, max_height: 32, window: 5}
  corr: {type: hamming_correlation, base: 0xA0140000, clock: 150MHz, max_width: 64, max_height: 32,
         max_disparity: 15, census_bits: 24}
  lrc: {type: lr_check, base: 0xA0150000, clock: 150MHz, max_width: 64, max_height: 32, max_disparity: 15}
  median: {type: median_filter, base: 0xA0160000, clock: 150MHz, max_width: 64, max_height: 32}
streams:
  - {from: dma0.m_axis_mm2s, to: mean_l.s_axis, depth: 16}
  - {from: dma1.m_axis_mm2s, to: mean_r.s_axis, depth: 16}
  - {from: mean_l.m_axis, to: census_l.s_axis, depth: 10}
  - {from: mean_r.m_axis, to: census_r.s_axis, depth: 16}
  - {from: census_l.m_axis, to: corr.s_axis_left, depth: 16}
  - {from: census_r.m_axis, to: corr.s_axis_right, depth: 16}
  - {from: corr.m_axis_disp_lr, to: lrc.s_axis_disp_lr, depth: 16}
  - {from: corr.m_axis_disp_rl, to: lrc.s_axis_disp_rl, depth: 16}
  - {from: lrc.m_axis, to: median.s_axis, depth: 0}
  - {from: median.m_axis, to: dma0.s_axis_s2mm, depth: 16}
