stereovp_add_gtest(cadence_uart_test SOURCES cadence_uart_test.cpp DEPS stereovp_periph LABELS unit SYSTEMC)
stereovp_add_gtest(gic400_test SOURCES gic400_test.cpp DEPS stereovp_periph LABELS unit SYSTEMC)
stereovp_add_gtest(gic400_registers_test SOURCES gic400_registers_test.cpp DEPS stereovp_periph LABELS unit SYSTEMC)
stereovp_add_gtest(zynqmp_apu_test SOURCES zynqmp_apu_test.cpp DEPS stereovp_periph LABELS unit SYSTEMC)
