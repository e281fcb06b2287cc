# The architecture's rules the CPU wrapper applies around Unicorn: no SystemC, no Unicorn.
stereovp_add_component(aarch64 SOURCES aarch64_mmu.cpp aarch64_insn.cpp)
stereovp_add_component(cpu
  SOURCES elf_image.cpp semihosting.cpp generic_timer.cpp unicorn_util.cpp arm_cpu.cpp arm_cpu_events.cpp arm_cpu_exceptions.cpp arm_cpu_memory.cpp
    arm_cpu_fp_traps.cpp a53_impdef_registers.cpp
  DEPS PkgConfig::SystemC stereovp_unicorn stereovp_common stereovp_aarch64)
