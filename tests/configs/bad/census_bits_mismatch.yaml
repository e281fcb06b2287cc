# A 5x5 census makes 24-bit codes but the correlation was sized for 48 bits.
# expect: 10:31: error: streams[0].to: census.m_axis carries census_bits 24 but corr.s_axis_left expects 48
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  census: {type: census_transform, base: 0xA0000000, window: 5}
  corr: {type: hamming_correlation, base: 0xA0010000, max_disparity: 15, census_bits: 48}
streams:
  - {from: census.m_axis, to: corr.s_axis_left}
