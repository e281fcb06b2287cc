stereovp_add_component(periph SOURCES cadence_uart.cpp gic400.cpp gic400_cpu_interface.cpp DEPS PkgConfig::SystemC stereovp_common)
