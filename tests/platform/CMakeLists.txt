stereovp_add_gtest(units_test SOURCES units_test.cpp DEPS stereovp_platform LABELS unit SYSTEMC)
