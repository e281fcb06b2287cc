stereovp_add_component(periph SOURCES cadence_uart.cpp cadence_uart_component.cpp gic400.cpp gic400_cpu_interface.cpp
  gic400_component.cpp zynqmp_apu.cpp zynqmp_apu_component.cpp plain_registers.cpp
  zynqmp_iou_scntrs_component.cpp camera_input.cpp camera_input_component.cpp
  dvs_scene.cpp dvs_stereo.cpp dvs_stereo_component.cpp
  DEPS PkgConfig::SystemC stereovp_common stereovp_bus stereovp_stream stereovp_kernels)
