# 2^64 does not fit the VP's 64-bit addresses (it wrapped to 0).
# expect: 6:27: error: components.ddr.base: '18446744073709551616' is out of range 0..0xFFFFFFFFFFFFFFFF (an unsigned 64-bit value)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x10000000000000000, size: 1GiB}
