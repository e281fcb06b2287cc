# A 5x5 census gives 24-bit codes; the correlation is set for 48 (the 7x7 census).
# expect: 12:9: error: streams[0].to: payload mismatch: cl.m_axis carries 24 valid bits, corr.s_axis_left expects 48
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  cl: {type: census_transform, base: 0xA0000000, window: 5}
  cr: {type: census_transform, base: 0xA0010000, window: 7}
  corr: {type: hamming_correlation, base: 0xA0020000, census_bits: 48}
streams:
  - from: cl.m_axis
    to: corr.s_axis_left
  - from: cr.m_axis
    to: corr.s_axis_right
