stereovp_add_component(mem SOURCES memory.cpp memory_component.cpp DEPS PkgConfig::SystemC stereovp_common stereovp_bus)
