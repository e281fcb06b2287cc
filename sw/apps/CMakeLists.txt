# Firmware applications: stereovp_firmware(NAME CONFIG <config> SOURCES ...).

# The loop body is 6 instructions (eor, subs, eor, eor, add, b.ne with GCC 12 -O2):
# 33333333 iterations are about 200 M instructions.
set(STEREOVP_COMPUTE_LOOP_ITERATIONS 33333333 CACHE STRING "compute_loop iterations")
set(STEREOVP_DMA_LOOPBACK_BYTES 262144 CACHE STRING "dma_loopback_poll/_irq bytes per transfer")
set(STEREOVP_DMA_LOOPBACK_REPEAT 4 CACHE STRING "dma_loopback_poll/_irq transfers")
set(STEREOVP_DMA_BENCH_BYTES 4194304 CACHE STRING "dma_loopback_bench bytes per transfer")
set(STEREOVP_DMA_BENCH_REPEAT 16 CACHE STRING "dma_loopback_bench transfers (default: 64 MiB in all)")
set(STEREOVP_DMA_CONTENTION_BYTES 4194304 CACHE STRING "dma_contention bytes per transfer and engine")
set(STEREOVP_DMA_CONTENTION_REPEAT 4 CACHE STRING "dma_contention transfers per engine")

stereovp_firmware(hello CONFIG zu9eg SOURCES hello/main.c)
stereovp_firmware(exit_code CONFIG zu9eg SOURCES exit_code/main.c)
stereovp_firmware(endless CONFIG zu9eg SOURCES endless/main.c)
stereovp_firmware(unmapped CONFIG zu9eg SOURCES unmapped/main.c)
stereovp_firmware(compute_loop CONFIG zu9eg SOURCES compute_loop/main.c
  DEFINES COMPUTE_LOOP_ITERATIONS=${STEREOVP_COMPUTE_LOOP_ITERATIONS}ull)
# 2 x (memset + memcpy) of 64 MiB for the ISS benchmark's store-heavy side.
set(STEREOVP_STORE_LOOP_BYTES 67108864 CACHE STRING "store_loop buffer size")
stereovp_firmware(store_loop CONFIG zu9eg SOURCES store_loop/main.c
  DEFINES STORE_LOOP_BYTES=${STEREOVP_STORE_LOOP_BYTES}u)
stereovp_firmware(undefined_instruction CONFIG zu9eg SOURCES undefined_instruction/main.c)
stereovp_firmware(semihost_calls CONFIG zu9eg SOURCES semihost_calls/main.c)
stereovp_firmware(timer_irq CONFIG zu9eg SOURCES timer_irq/main.c)

stereovp_firmware(dma_loopback_poll CONFIG zu9eg SOURCES dma_loopback/main.c
  DEFINES DMA_LOOPBACK_IRQ=0 DMA_LOOPBACK_BYTES=${STEREOVP_DMA_LOOPBACK_BYTES}u
          DMA_LOOPBACK_REPEAT=${STEREOVP_DMA_LOOPBACK_REPEAT}u DMA_LOOPBACK_VERIFY_ALL=1)
stereovp_firmware(dma_loopback_irq CONFIG zu9eg SOURCES dma_loopback/main.c
  DEFINES DMA_LOOPBACK_IRQ=1 DMA_LOOPBACK_BYTES=${STEREOVP_DMA_LOOPBACK_BYTES}u
          DMA_LOOPBACK_REPEAT=${STEREOVP_DMA_LOOPBACK_REPEAT}u DMA_LOOPBACK_VERIFY_ALL=1)
# Benchmark variant: interrupt-driven, verifies only the last transfer.
stereovp_firmware(dma_loopback_bench CONFIG zu9eg SOURCES dma_loopback/main.c
  DEFINES DMA_LOOPBACK_IRQ=1 DMA_LOOPBACK_BYTES=${STEREOVP_DMA_BENCH_BYTES}u
          DMA_LOOPBACK_REPEAT=${STEREOVP_DMA_BENCH_REPEAT}u DMA_LOOPBACK_VERIFY_ALL=0)

stereovp_firmware(dma_contention CONFIG zu9eg_contention SOURCES dma_contention/main.c
  DEFINES DMA_CONTENTION_BYTES=${STEREOVP_DMA_CONTENTION_BYTES}u
          DMA_CONTENTION_REPEAT=${STEREOVP_DMA_CONTENTION_REPEAT}u)

set(STEREOVP_CENSUS_FRAMES 3 CACHE STRING "census_stereo frames")
stereovp_firmware(census_stereo CONFIG census_640x480 SOURCES census_stereo/main.c
  DEFINES CENSUS_FRAMES=${STEREOVP_CENSUS_FRAMES}u)
# A small frame of the same pipeline for the VP's bit-exactness test
# (tests/integration/test_census.py): the blocks accept any size up to max_width/max_height.
stereovp_firmware(census_stereo_small CONFIG census_640x480 SOURCES census_stereo/main.c
  DEFINES CENSUS_FRAMES=2u CENSUS_WIDTH=96u CENSUS_HEIGHT=64u)
# 20 frames for bench/census_speed.py: the VP's per-frame wall time by difference with census_stereo.
stereovp_firmware(census_stereo_bench CONFIG census_640x480 SOURCES census_stereo/main.c DEFINES CENSUS_FRAMES=20u)
# Aloe at x0.3 (385x333, where D = 64 covers every disparity), delta 2: bench/aloe_vp.py.
stereovp_firmware(census_stereo_aloe CONFIG census_640x480 SOURCES census_stereo/main.c
  DEFINES CENSUS_FRAMES=1u CENSUS_WIDTH=385u CENSUS_HEIGHT=333u CENSUS_LR_DELTA=2u)
