# The key cpu appears twice.
# expect: 5:1: error: cpu: duplicate key 'cpu'
platform: {name: bad}
cpu: {frequency: 1GHz}
cpu: {frequency: 2GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
