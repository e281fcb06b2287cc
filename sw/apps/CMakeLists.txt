# Firmware applications: stereovp_firmware(NAME CONFIG <config> SOURCES ...).
# Sizes, counts and algorithm settings are run-time arguments (`stereovp run ... -- ARG...`,
# sw/README.md); separate apps only where the code differs.

stereovp_firmware(hello CONFIG zu9eg SOURCES hello/main.c)
stereovp_firmware(exit_code CONFIG zu9eg SOURCES exit_code/main.c)
stereovp_firmware(endless CONFIG zu9eg SOURCES endless/main.c)
stereovp_firmware(unmapped CONFIG zu9eg SOURCES unmapped/main.c)
stereovp_firmware(compute_loop CONFIG zu9eg SOURCES compute_loop/main.c)
stereovp_firmware(store_loop CONFIG zu9eg SOURCES store_loop/main.c)
stereovp_firmware(mem_routines CONFIG zu9eg SOURCES mem_routines/main.c)
stereovp_firmware(undefined_instruction CONFIG zu9eg SOURCES undefined_instruction/main.c)
stereovp_firmware(semihost_calls CONFIG zu9eg SOURCES semihost_calls/main.c)
stereovp_firmware(print_args CONFIG zu9eg SOURCES print_args/main.c)
stereovp_firmware(timer_irq CONFIG zu9eg SOURCES timer_irq/main.c)
# Runs at EL3 (stereovp run ... --set cpu.start_el=3): MMU, caches, IRQs and faults at EL3.
stereovp_firmware(el3_boot CONFIG zu9eg SOURCES el3_boot/main.c EL 3)

# Polling and interrupt-driven: the same loopback, different waiting code.
stereovp_firmware(dma_loopback_poll CONFIG zu9eg SOURCES dma_loopback/main.c DEFINES DMA_LOOPBACK_IRQ=0)
stereovp_firmware(dma_loopback_irq CONFIG zu9eg SOURCES dma_loopback/main.c DEFINES DMA_LOOPBACK_IRQ=1)

stereovp_firmware(dma_contention CONFIG zu9eg_contention SOURCES dma_contention/main.c)

# Pipelines of two images in, one disparity map out: one driver
# (stereo_pipeline/main.c), a header per pipeline naming the roles and options.
# Its input side is the roles header's (stereo_pipeline/input.h): DMA-fed from
# DDR (dma_roles.h, input_dma.c) or camera-fed (camera_roles.h, input_camera.c).
set(STEREO_PIPELINE_SOURCES stereo_pipeline/main.c stereo_pipeline/dma_engines.c ../lib/dma_channel.c)
set(STEREO_PIPELINE_DMA_SOURCES ${STEREO_PIPELINE_SOURCES} stereo_pipeline/input_dma.c)
set(STEREO_PIPELINE_CAMERA_SOURCES ${STEREO_PIPELINE_SOURCES} stereo_pipeline/input_camera.c ../drivers/camera/camera.c)
stereovp_firmware(census_stereo CONFIG census_640x480 SOURCES ${STEREO_PIPELINE_DMA_SOURCES}
                  DEFINES PIPELINE_HEADER=apps/census_stereo/pipeline.h)
stereovp_firmware(adsw_stereo CONFIG adsw_640x480 SOURCES ${STEREO_PIPELINE_DMA_SOURCES}
                  DEFINES PIPELINE_HEADER=apps/adsw_stereo/pipeline.h)
stereovp_firmware(crossb_stereo CONFIG crossb_640x480 SOURCES ${STEREO_PIPELINE_DMA_SOURCES}
                  DEFINES PIPELINE_HEADER=apps/crossb_stereo/pipeline.h)
stereovp_firmware(crossb_camera CONFIG crossb_camera_640x480 SOURCES ${STEREO_PIPELINE_CAMERA_SOURCES}
                  DEFINES PIPELINE_HEADER=apps/crossb_camera/pipeline.h)

# The thesis system, pipelined (sw/apps/xf_stereo/system.h maps the configs' instances to their roles):
# the same code on the StereoBM and the SemiGlobalBM SoC.
stereovp_firmware(xf_stereo_bm CONFIG zu9eg_xf_bm_1080p SOURCES xf_stereo/main.c ../lib/stereo_calibration.c ../lib/dma_channel.c)
stereovp_firmware(xf_stereo_sgbm CONFIG zu9eg_xf_sgbm_1080p SOURCES xf_stereo/main.c ../lib/stereo_calibration.c ../lib/dma_channel.c)
# Misbehaving firmware (tests/integration/test_misbehave.py): `misbehave CASE`,
# built for each config whose cases it runs (DMA loopback; HLS blocks).
stereovp_firmware(misbehave CONFIG zu9eg SOURCES misbehave/main.c)
stereovp_firmware(misbehave_census CONFIG census_640x480 SOURCES misbehave/main.c)

# Event-camera stereo (seeds/004): DVS pair -> spiking network -> S2MM; one source, an ELF per SoC
# (the random-dot and the Aloe network differ in their synthesised sizes).
set(EVENT_STEREO_SOURCES event_stereo/main.c ../lib/dma_channel.c ../drivers/dvs/dvs.c)
stereovp_firmware(event_stereo CONFIG events_rds SOURCES ${EVENT_STEREO_SOURCES})
stereovp_firmware(event_stereo_aloe CONFIG events_aloe SOURCES ${EVENT_STEREO_SOURCES})
