# Two accelerators whose 64 KiB register windows overlap.
# expect: 8:37: error: components.mean_r.base: region mean_r [0xA0000000, 0xA0010000) overlaps mean_l [0xA0000000, 0xA0010000)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  mean_l: {type: mean_filter, base: 0xA0000000}
  mean_r: {type: mean_filter, base: 0xA0000000}
