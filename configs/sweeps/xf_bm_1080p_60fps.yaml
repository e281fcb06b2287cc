# docs/EXPLORING.md: the cheapest XfOpenCV StereoBM system that sustains 60 fps
# at 1920x1080 with 160 disparities. Cost: LUT (the catalog's estimates); the
# matcher's parallel_units set its II (160 / units); timing-only runs.
#   build/platform/stereovp calibrate --identity 1920x1080 --params build/identity_1920x1080.bin
#   build/platform/stereovp sweep configs/sweeps/xf_bm_1080p_60fps.yaml -o out/xf_bm_60fps
base: ../zu9eg_xf_bm_1080p.yaml
firmware: ../../build/sw/apps/xf_stereo_bm.elf
args: [--algo, bm, --width, 1920, --height, 1080, --frames, 3]
load: [../../build/identity_1920x1080.bin@calib]
timing_only: true
max_time: 2s
parameters:
  clock: {set: "components.{rectmap,remap_l,remap_r,bm}.clock", values: [150MHz, 200MHz, 250MHz, 255MHz, 260MHz, 300MHz]}
  pu: {set: components.bm.parallel_units, values: [160, 80, 40, 32, 20, 16]}
