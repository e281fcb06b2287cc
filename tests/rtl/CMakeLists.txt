# The census blocks' generated RTL, Verilated at build time and run against
# their kernels' line-streaming forms (tests/rtl/<type>_rtl_test.cpp): the demo
# config's instances and other parameters (pipeline_small, rtl_variants).
if(NOT TARGET stereovp_verilated)
  return()
endif()
# The firmware build generates census_640x480's files; a tree without firmware
# (the sanitized one) generates them here.
if(NOT TARGET stereovp_gen_census_640x480)
  stereovp_generate_soc(census_640x480)
endif()
if(NOT TARGET stereovp_gen_pipeline_small)
  stereovp_generate_soc(pipeline_small CONFIG ${PROJECT_SOURCE_DIR}/tests/configs/pipeline_small.yaml)
endif()
stereovp_generate_soc(rtl_variants CONFIG ${PROJECT_SOURCE_DIR}/tests/configs/rtl_variants.yaml)

# stereovp_rtl_test(CONFIG INSTANCE TYPE): test rtl_<INSTANCE>_<CONFIG>.
function(stereovp_rtl_test config instance type)
  set(_name rtl_${instance}_${config})
  stereovp_verilate_instance(${config} ${instance})
  stereovp_add_gtest(${_name} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${type}_rtl_test.cpp
    DEPS ${STEREOVP_VERILATED_TARGET} stereovp_kernels opencv_core opencv_imgproc opencv_imgcodecs
    LABELS rtl unit)
  target_compile_definitions(${_name} PRIVATE STEREOVP_RTL_PARAMS="${STEREOVP_VERILATED_PARAMS}")
endfunction()

stereovp_rtl_test(census_640x480 mean_left mean_filter)
stereovp_rtl_test(census_640x480 census_left census_transform)
stereovp_rtl_test(census_640x480 hamming hamming_correlation)
stereovp_rtl_test(census_640x480 lr_check lr_check)
stereovp_rtl_test(census_640x480 median median_filter)
stereovp_rtl_test(pipeline_small census_l census_transform)
stereovp_rtl_test(pipeline_small corr hamming_correlation)
stereovp_rtl_test(pipeline_small lrc lr_check)
stereovp_rtl_test(rtl_variants mean5 mean_filter)
stereovp_rtl_test(rtl_variants median5 median_filter)
stereovp_rtl_test(rtl_variants median7 median_filter)
stereovp_rtl_test(rtl_variants census3 census_transform)
