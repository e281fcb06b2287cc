# The OCM lies inside the DDR.
# expect: 7:27: error: components.ocm.base: region ocm [0x1000000, 0x1040000) overlaps ddr [0x0, 0x40000000)
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  ocm: {type: sram, base: 0x1000000, size: 256KiB}
