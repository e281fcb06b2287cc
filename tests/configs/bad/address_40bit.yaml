# The Cortex-A53 has a 40-bit physical address space: 1 TiB at 0x100_0000_0000 is beyond it.
# expect: 6:27: error: components.ddr.base: region ddr [0x10000000000, 0x10040000000) lies beyond the Cortex-A53's 40-bit physical address space (which ends at 0x10000000000)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x10000000000, size: 1GiB}
