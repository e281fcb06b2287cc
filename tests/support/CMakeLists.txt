add_library(stereovp_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(stereovp_sc_gtest_main PUBLIC GTest::gtest PkgConfig::SystemC)
