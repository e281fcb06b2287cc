stereovp_add_component(mem SOURCES memory.cpp DEPS PkgConfig::SystemC)
