# A misspelt key: 'frequncy' instead of 'frequency' (did-you-mean), which also
# leaves the required 'frequency' missing.
# expect: 7:3: error: cpu.frequncy: unknown key 'frequncy' (did you mean 'frequency'?)
# expect: 7:3: error: cpu.frequency: missing required key 'frequency'
platform: {name: bad}
cpu:
  frequncy: 1GHz
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
