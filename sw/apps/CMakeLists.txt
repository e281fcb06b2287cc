# Firmware applications: stereovp_firmware(NAME CONFIG <config> SOURCES ...).
# Sizes, counts and algorithm settings are run-time arguments (`stereovp run ... -- ARG...`,
# sw/README.md); separate apps only where the code differs.

stereovp_firmware(hello CONFIG zu9eg SOURCES hello/main.c)
stereovp_firmware(exit_code CONFIG zu9eg SOURCES exit_code/main.c)
stereovp_firmware(endless CONFIG zu9eg SOURCES endless/main.c)
stereovp_firmware(unmapped CONFIG zu9eg SOURCES unmapped/main.c)
stereovp_firmware(compute_loop CONFIG zu9eg SOURCES compute_loop/main.c)
stereovp_firmware(store_loop CONFIG zu9eg SOURCES store_loop/main.c)
stereovp_firmware(undefined_instruction CONFIG zu9eg SOURCES undefined_instruction/main.c)
stereovp_firmware(semihost_calls CONFIG zu9eg SOURCES semihost_calls/main.c)
stereovp_firmware(print_args CONFIG zu9eg SOURCES print_args/main.c)
stereovp_firmware(timer_irq CONFIG zu9eg SOURCES timer_irq/main.c)

# Polling and interrupt-driven: the same loopback, different waiting code.
stereovp_firmware(dma_loopback_poll CONFIG zu9eg SOURCES dma_loopback/main.c DEFINES DMA_LOOPBACK_IRQ=0)
stereovp_firmware(dma_loopback_irq CONFIG zu9eg SOURCES dma_loopback/main.c DEFINES DMA_LOOPBACK_IRQ=1)

stereovp_firmware(dma_contention CONFIG zu9eg_contention SOURCES dma_contention/main.c)

stereovp_firmware(census_stereo CONFIG census_640x480 SOURCES census_stereo/main.c)
