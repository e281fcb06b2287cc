# Kernel tests: the shared kernels' tests are listed; a kernel named after its
# catalog type has tests/models/kernels/<type>_test.cpp, found by that name.
stereovp_catalog_sources(_type_kernel_tests ${CMAKE_CURRENT_SOURCE_DIR} _test.cpp)
stereovp_add_gtest(kernels_test
  SOURCES
    census_test.cpp
    correlation_test.cpp
    validation_test.cpp
    pipeline_test.cpp
    aer_test.cpp
    stereo_dvs_test.cpp
    spiking_stereo_test.cpp
    ${_type_kernel_tests}
  DEPS stereovp_kernels opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d stereovp_calibration_block
  LABELS kernels unit)
