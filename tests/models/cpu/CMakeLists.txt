stereovp_add_gtest(elf_image_test SOURCES elf_image_test.cpp DEPS stereovp_cpu LABELS unit)
stereovp_add_gtest(semihosting_test SOURCES semihosting_test.cpp DEPS stereovp_cpu LABELS unit)
stereovp_add_gtest(arm_cpu_test SOURCES arm_cpu_test.cpp DEPS stereovp_cpu stereovp_bus stereovp_mem LABELS unit SYSTEMC)
