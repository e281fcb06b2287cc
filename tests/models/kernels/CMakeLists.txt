stereovp_add_gtest(kernels_test
  SOURCES
    mean_filter_test.cpp
    census_test.cpp
    correlation_test.cpp
    validation_test.cpp
    median_filter_test.cpp
    pipeline_test.cpp
  DEPS stereovp_kernels opencv_core opencv_imgproc opencv_imgcodecs
  LABELS kernels unit)
