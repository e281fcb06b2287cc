# Two filters feeding each other: each waits for the other's first line, so neither starts.
# expect: 12:5: error: streams[1]: streams form a loop of blocks (a -> b -> a); each waits for the other's output, so none ever starts
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  a: {type: mean_filter, base: 0xA0000000}
  b: {type: mean_filter, base: 0xA0010000}
streams:
  - from: a.m_axis
    to: b.s_axis
  - from: b.m_axis
    to: a.s_axis
