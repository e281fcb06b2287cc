stereovp_add_gtest(elf_image_test SOURCES elf_image_test.cpp DEPS stereovp_cpu LABELS unit)
# The firmware's command-line splitter is plain C: the round-trip test runs it on the host.
stereovp_add_gtest(semihosting_test SOURCES semihosting_test.cpp ${PROJECT_SOURCE_DIR}/sw/bsp/command_line.c
  DEPS stereovp_cpu LABELS unit)
target_include_directories(semihosting_test PRIVATE ${PROJECT_SOURCE_DIR}/sw)
stereovp_add_gtest(arm_cpu_test SOURCES arm_cpu_test.cpp DEPS stereovp_cpu stereovp_bus stereovp_mem LABELS unit SYSTEMC)
stereovp_add_gtest(arm_cpu_el_test SOURCES arm_cpu_el_test.cpp DEPS stereovp_cpu stereovp_bus stereovp_mem LABELS unit SYSTEMC)
stereovp_add_gtest(aarch64_mmu_test SOURCES aarch64_mmu_test.cpp DEPS stereovp_aarch64 LABELS unit)
stereovp_add_gtest(aarch64_insn_test SOURCES aarch64_insn_test.cpp DEPS stereovp_aarch64 LABELS unit)
