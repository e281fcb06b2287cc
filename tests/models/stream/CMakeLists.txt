stereovp_add_gtest(axi_stream_test SOURCES axi_stream_test.cpp DEPS stereovp_stream LABELS unit SYSTEMC)
