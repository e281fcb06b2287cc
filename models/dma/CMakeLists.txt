stereovp_add_component(dma SOURCES axi_dma.cpp axi_dma_transfer.cpp axi_dma_component.cpp
  DEPS PkgConfig::SystemC stereovp_common stereovp_bus stereovp_stream)
