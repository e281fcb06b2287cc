stereovp_add_component(periph SOURCES cadence_uart.cpp gic400.cpp DEPS PkgConfig::SystemC stereovp_common)
