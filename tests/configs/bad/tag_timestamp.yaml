# A timestamp (or any tag beyond null, bool, int, float, str) is no config value.
# expect: 3:29: error: unsupported tag !!timestamp (values are numbers, true/false, text or null)
platform: {name: bad, date: !!timestamp x}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
