stereovp_add_component(bus SOURCES router.cpp traffic_stats.cpp bus_resource.cpp interconnect.cpp
  DEPS PkgConfig::SystemC stereovp_common)
