stereovp_add_gtest(axi_stream_test SOURCES axi_stream_test.cpp DEPS stereovp_stream LABELS unit SYSTEMC)
stereovp_add_gtest(cdc_fifo_test SOURCES cdc_fifo_test.cpp DEPS stereovp_stream LABELS unit)
