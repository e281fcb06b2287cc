add_library(stereovp_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(stereovp_sc_gtest_main PUBLIC GTest::gtest PkgConfig::SystemC)

# What every SystemC bench uses: completion of its bodies, the TLM-2.0 protocol checker.
add_library(stereovp_sc_test_support STATIC sc_bench.cpp tlm_protocol_checker.cpp)
target_include_directories(stereovp_sc_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp_sc_test_support PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp_sc_test_support PUBLIC GTest::gtest PkgConfig::SystemC stereovp_instrumentation)

# The helpers' own tests: a deliberately broken target must fail the checker.
stereovp_add_gtest(sc_test_support_test SOURCES tlm_protocol_checker_test.cpp sc_bench_test.cpp LABELS unit SYSTEMC)
