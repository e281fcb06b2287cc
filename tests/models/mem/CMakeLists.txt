stereovp_add_gtest(memory_test SOURCES memory_test.cpp DEPS stereovp_mem LABELS unit SYSTEMC)
