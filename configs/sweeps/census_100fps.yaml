# docs/EXPLORING.md: the census pipeline's cheapest design for 640x480 at >= 100 fps.
# Cost: the blocks' LUT (the catalog's estimates); the Hamming block's parallel_units
# set its II (65 candidates / units), the other blocks stay at II 1.
#   build/platform/stereovp sweep configs/sweeps/census_100fps.yaml -o out/census_100fps
base: ../census_640x480.yaml
firmware: ../../build/sw/apps/census_stereo.elf
args: [--width, 640, --height, 480, --frames, 3]
max_time: 2s
design: grid
parameters:
  clock: {set: "components.{mean_*,census_*,hamming,lr_check,median}.clock",
          values: [100MHz, 150MHz, 200MHz, 250MHz, 300MHz, 400MHz, 500MHz]}
  pu: {set: components.hamming.parallel_units, values: [65, 13, 5, 1]}
  dma_width: {set: "components.{dma_left,dma_right}.data_width", values: [32, 64]}
derived:
  hamming_ii: {set: components.hamming.ii, expr: "65 // pu"}
