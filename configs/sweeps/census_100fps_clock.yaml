# docs/EXPLORING.md, step 2: the lowest block clock that gives >= 100 fps at
# 640x480 for the two cheapest candidates of census_100fps.yaml.
#   build/platform/stereovp sweep configs/sweeps/census_100fps_clock.yaml -o out/census_100fps_clock
base: ../census_640x480.yaml
firmware: ../../build/sw/apps/census_stereo.elf
args: [--width, 640, --height, 480, --frames, 3]
max_time: 2s
parameters:
  clock: {set: "components.{mean_*,census_*,hamming,lr_check,median}.clock",
          range: {from: 150MHz, to: 500MHz, step: 10MHz}}
  pu: {set: components.hamming.parallel_units, values: [13, 5]}
derived:
  hamming_ii: {set: components.hamming.ii, expr: "65 // pu"}
constraints:
  - "(pu == 13 and clock <= 200000000) or (pu == 5 and clock >= 400000000)"
