# What every stereovp firmware object shares, in one place: the toolchain file,
# stereovp_firmware() and the installed SDK's Makefile fragment (stereovp.mk)
# all read it.
#
#  -mstrict-align: the MMU stays off, so all data accesses are Device-nGnRnE
#                  and an unaligned access faults on real hardware.
#  -mno-outline-atomics: the Linux default calls libgcc helpers that probe
#                  the kernel's HWCAPs, which do not exist here.
set(STEREOVP_FW_ARCH_FLAGS
    -mcpu=cortex-a53 -mstrict-align -mno-outline-atomics -fno-pie -fno-stack-protector -fno-common
    -ffunction-sections -fdata-sections -fno-asynchronous-unwind-tables)
set(STEREOVP_FW_LINK_FLAGS -nostartfiles -static -no-pie)
# -g: symbols and line info for the VP's fault reports, --trace-insn and GDB;
# debug sections are not loaded, so the image in memory is the same.
set(STEREOVP_FW_OPT_FLAGS -O2 -g)

# BSP and drivers, relative to the sw/ (or installed SDK) directory.
set(STEREOVP_FW_BSP_SOURCES
    bsp/start.S
    bsp/vectors.S
    bsp/args.c
    bsp/command_line.c
    bsp/config_note.c
    bsp/console.c
    bsp/exception.c
    bsp/exit.c
    bsp/mem.c
    drivers/uart/uart.c
    drivers/gic/gic.c
    drivers/timer/timer.c
    drivers/axidma/axidma.c
    drivers/hls/hls.c
    lib/options.c)
