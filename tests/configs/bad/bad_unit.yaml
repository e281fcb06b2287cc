# 'Gb' is not a size unit (sizes use B, KiB, MiB, GiB, TiB).
# expect: 6:38: error: components.ddr.size: unknown unit 'Gb' for a size (use B, KiB, MiB, GiB, TiB)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 2Gb}
