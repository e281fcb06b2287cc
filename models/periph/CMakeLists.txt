stereovp_add_component(periph SOURCES cadence_uart.cpp gic400.cpp gic400_cpu_interface.cpp zynqmp_apu.cpp plain_registers.cpp DEPS PkgConfig::SystemC stereovp_common)
