/*
 * stereovp firmware linker script. The MEMORY block comes from the
 * generated soc_memory.ld of the config (regions DDR, OCM, ...), so the
 * image always matches the SoC it is built for.
 *
 * DDR layout (see sw/README.md):
 *   ORIGIN(DDR) + __load_offset : .text .rodata .data .tdata .tbss .bss
 *   __heap_start .. __heap_end  : malloc/sbrk (DMA buffers come from here)
 *   __stack_limit .. __stack_top: the one EL1 stack, at the end of DDR
 */
INCLUDE soc_memory.ld

ENTRY(_start)

/* Overridable with -Wl,--defsym. */
__load_offset = DEFINED(__load_offset) ? __load_offset : 0x100000;
__stack_size = DEFINED(__stack_size) ? __stack_size : 0x10000;

PHDRS
{
    text PT_LOAD FLAGS(5);   /* R X */
    data PT_LOAD FLAGS(6);   /* R W */
    tls PT_TLS FLAGS(4);
    bss PT_LOAD FLAGS(6);
}

SECTIONS
{
    .text ORIGIN(DDR) + __load_offset : ALIGN(0x800) {
        KEEP(*(.text.boot))
        . = ALIGN(0x800);
        KEEP(*(.text.vectors))
        *(.text.unlikely .text.unlikely.*)
        *(.text.startup .text.startup.*)
        *(.text .text.*)
        *(.init .init.*)
        *(.fini .fini.*)
    } >DDR :text

    .rodata : ALIGN(16) {
        *(.rodata .rodata.*)
        *(.data.rel.ro .data.rel.ro.*)
        *(.got .got.*)
        . = ALIGN(8);
        PROVIDE_HIDDEN(__preinit_array_start = .);
        KEEP(*(.preinit_array))
        PROVIDE_HIDDEN(__preinit_array_end = .);
        PROVIDE_HIDDEN(__init_array_start = .);
        KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*) SORT_BY_INIT_PRIORITY(.ctors.*)))
        KEEP(*(.init_array .ctors))
        PROVIDE_HIDDEN(__init_array_end = .);
        PROVIDE_HIDDEN(__fini_array_start = .);
        KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*) SORT_BY_INIT_PRIORITY(.dtors.*)))
        KEEP(*(.fini_array .dtors))
        PROVIDE_HIDDEN(__fini_array_end = .);
    } >DDR :text

    /* The config hash note (bsp/config_note.c), read by the VP. */
    .note.stereovp.config : ALIGN(4) {
        KEEP(*(.note.stereovp.config))
    } >DDR :text

    /* Data starts on a page of its own: a store to a page that holds
       translated code takes the ISS's self-modifying-code check. */
    .data : ALIGN(4096) {
        *(.data .data.*)
        *(.sdata .sdata.*)
    } >DDR :data

    /* TLS template, used in place as the single thread's TLS block. */
    .tdata : ALIGN(16) {
        *(.tdata .tdata.*)
    } >DDR :data :tls
    __tls_base = ADDR(.tdata);
    __tdata_source = LOADADDR(.tdata);
    __tdata_size = SIZEOF(.tdata);

    .tbss (NOLOAD) : ALIGN(16) {
        __bss_start = .;
        *(.tbss .tbss.*)
        *(.tcommon)
    } >DDR :tls :bss
    __tbss_offset = ADDR(.tbss) - ADDR(.tdata);
    __tbss_size = SIZEOF(.tbss);
    __tls_align = MAX(ALIGNOF(.tdata), ALIGNOF(.tbss));
    __arm64_tls_tcb_offset = MAX(16, __tls_align);

    /* .tbss does not advance '.'; reserve its space explicitly. */
    .tbss_space (NOLOAD) : {
        . = ADDR(.tbss) + SIZEOF(.tbss);
    } >DDR :bss

    .bss (NOLOAD) : ALIGN(16) {
        *(.sbss .sbss.*)
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(16);
        __bss_end = .;
    } >DDR :bss

    /* cpu.stack_top of the config (soc_memory.ld); the end of DDR by default. */
    __stack_top = DEFINED(__soc_stack_top) ? __soc_stack_top : ORIGIN(DDR) + LENGTH(DDR);
    __stack_limit = __stack_top - __stack_size;
    __heap_start = ALIGN(__bss_end, 64);
    __heap_end = __stack_limit;
    PROVIDE(end = __heap_start);

    ASSERT(__stack_top % 16 == 0, "stack top must be 16-byte aligned")
    ASSERT(__heap_start < __heap_end, "no room left for heap and stack in DDR")

    /DISCARD/ : {
        *(.note .note.*)
        *(.eh_frame .eh_frame.*)
        *(.comment)
    }
}
