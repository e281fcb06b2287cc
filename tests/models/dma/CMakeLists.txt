stereovp_add_gtest(axi_dma_test SOURCES axi_dma_test.cpp DEPS stereovp_dma stereovp_mem LABELS unit SYSTEMC)
