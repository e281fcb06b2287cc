# max_disparity 255 makes the invalid value 256, which does not fit 8 output bits.
# expect: 8:59: error: components.lrc2.max_disparity: invalid value 256 does not fit 8 output bits
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  lrc: {type: lr_check, base: 0xA0000000, max_disparity: 254}
  lrc2: {type: lr_check, base: 0xA0010000, max_disparity: 255}
