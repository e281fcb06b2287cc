stereovp_add_gtest(stream_block_test SOURCES stream_block_test.cpp DEPS stereovp_accel LABELS unit SYSTEMC)
