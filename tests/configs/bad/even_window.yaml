# Window sizes of the mean filter are odd.
# expect: 7:71: error: components.mean.window: '4' must be odd
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  mean: {type: mean_filter, base: 0xA0000000, max_width: 640, window: 4}
