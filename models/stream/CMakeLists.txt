stereovp_add_component(stream SOURCES axi_stream.cpp cdc_fifo.cpp DEPS PkgConfig::SystemC stereovp_common)
