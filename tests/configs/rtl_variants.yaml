# Window sizes of the census blocks beside the demo's, for the RTL tests
# (tests/rtl): each instance is Verilated and run against its kernel.
platform: {name: rtl_variants, description: RTL test blocks at other window sizes}
cpu: {frequency: 1.2GHz}
interconnect:
  ports:
    hp0: {data_width: 128, clock: 250MHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 2GiB}
  mean5: {type: mean_filter, base: 0xA0100000, max_width: 128, max_height: 64, window: 5}
  median5: {type: median_filter, base: 0xA0110000, max_width: 128, max_height: 64, window: 5}
  median7: {type: median_filter, base: 0xA0120000, max_width: 128, max_height: 64, window: 7}
  census3: {type: census_transform, base: 0xA0130000, max_width: 128, max_height: 64, window: 3}
