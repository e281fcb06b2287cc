stereovp_add_component(stream SOURCES axi_stream.cpp DEPS PkgConfig::SystemC stereovp_common)
