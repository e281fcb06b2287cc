# The block framework's bench, and one bench per block type found by its name
# (tests/models/accel/<type>_test.cpp). The accel library is linked whole: the
# benches build blocks through the registrations in its model files.
stereovp_catalog_sources(_block_tests ${CMAKE_CURRENT_SOURCE_DIR} _test.cpp)
stereovp_add_gtest(accel_test SOURCES stream_block_test.cpp same_instant_test.cpp ${_block_tests}
  DEPS "$<LINK_LIBRARY:WHOLE_ARCHIVE,stereovp_accel>" stereovp_kernels stereovp_calibration_block opencv_core opencv_imgproc opencv_imgcodecs
  LABELS unit SYSTEMC)
