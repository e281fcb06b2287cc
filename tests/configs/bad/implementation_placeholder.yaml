# Only a type with a real RTL datapath can run as rtl; the x-Sobel has the placeholder core.
# expect: 7:69: error: components.sobel.implementation: type xsobel_prefilter has no RTL datapath (only the placeholder core), so it cannot run as rtl; types with one: census_transform, hamming_correlation, lr_check, mean_filter, median_filter
platform: {name: bad}
cpu: {frequency: 1GHz}
components:
  ddr: {type: ddr4, base: 0x0, size: 1GiB}
  sobel: {type: xsobel_prefilter, base: 0xA0000000, implementation: rtl}
