stereovp_add_gtest(units_test SOURCES units_test.cpp DEPS stereovp_platform LABELS unit SYSTEMC)
# SYSTEMC: stereovp_platform links libsystemc, whose main() would otherwise win.
stereovp_add_gtest(platform_util_test SOURCES sha256_test.cpp process_test.cpp pgm_test.cpp image_format_test.cpp event_summary_test.cpp
  DEPS stereovp_platform opencv_imgcodecs LABELS unit SYSTEMC)

# `cmake --install` into a scratch prefix, then the installed binary from another directory.
add_test(NAME platform.install_relocatable
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test
          -DSOURCE=${PROJECT_SOURCE_DIR} -DELF=${STEREOVP_FIRMWARE_DIR}/hello.elf
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(platform.install_relocatable PROPERTIES LABELS integration)
