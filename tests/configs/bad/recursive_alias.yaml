# An anchor whose own content refers to it: expanding it would never end.
# expect: 4:10: error: recursive alias: this node contains an alias to itself
platform: {name: bad}
streams: &s [*s]
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
