stereovp_add_component(cpu
  SOURCES elf_image.cpp semihosting.cpp generic_timer.cpp unicorn_util.cpp arm_cpu.cpp arm_cpu_events.cpp register_dump.cpp arm_cpu_debug.cpp
  DEPS PkgConfig::SystemC stereovp_unicorn stereovp_common stereovp_debug)
