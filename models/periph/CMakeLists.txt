stereovp_add_component(periph SOURCES cadence_uart.cpp cadence_uart_component.cpp gic400.cpp gic400_component.cpp
  DEPS PkgConfig::SystemC stereovp_common)
