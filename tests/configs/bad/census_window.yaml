# A 9x9 census is larger than the catalog allows (its 80 bits would not fit 64).
# expect: 7:62: error: components.census.window: '9' is out of range 3..7
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  census: {type: census_transform, base: 0xA0000000, window: 9}
