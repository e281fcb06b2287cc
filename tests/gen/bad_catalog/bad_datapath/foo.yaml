# rtl_datapath names a template of gen/templates/datapath/.
# expect: 8:15: error: rtl_datapath: no datapath template 'sobel' (gen/templates/datapath/: census_transform, hamming_correlation, lr_check, mean_filter, median_filter)
type: foo
kind: hls
c_prefix: FOO
streams:
  - {name: s_axis, dir: in, width: 8}
rtl_datapath: sobel
