# Included by sw/CMakeLists.txt when the host (VP) project does add_subdirectory(sw).
# Wraps the cross-compiled firmware project in ExternalProject `stereovp_firmware`:
#
#   stereovp_firmware          target: generates soc.h for each config, then
#                              configures and builds sw/ with the AArch64 toolchain
#   STEREOVP_FIRMWARE_DIR      where the ELFs land: ${CMAKE_BINARY_DIR}/sw/apps/<name>.elf
#   STEREOVP_FIRMWARE_CONFIGS  configs the firmware is built for (those of
#                              STEREOVP_FIRMWARE_CONFIG_NAMES present in configs/)
include(ExternalProject)

# A second build of the VP (the sanitized one) can reuse the ELFs of the first:
# they do not depend on how the host is compiled.
set(STEREOVP_PREBUILT_FIRMWARE_DIR "" CACHE PATH
    "firmware ELF directory of another build to use instead of cross-compiling sw/ again")
if(STEREOVP_PREBUILT_FIRMWARE_DIR)
  set(STEREOVP_FIRMWARE_DIR "${STEREOVP_PREBUILT_FIRMWARE_DIR}" CACHE INTERNAL "firmware ELF directory")
  add_custom_target(stereovp_firmware)
  return()
endif()

# The configs sw/apps/CMakeLists.txt builds apps for. A plain variable, not a
# cache entry, so a build directory made before a config was added still gets it.
set(STEREOVP_FIRMWARE_CONFIG_NAMES zu9eg zu9eg_contention census_640x480 zu9eg_xf_bm_1080p zu9eg_xf_sgbm_1080p
    adsw_640x480 crossb_640x480 crossb_camera_640x480 events_rds events_aloe)

set(_fw_configs)
set(_fw_deps)
foreach(_config IN LISTS STEREOVP_FIRMWARE_CONFIG_NAMES)
  if(NOT EXISTS "${PROJECT_SOURCE_DIR}/configs/${_config}.yaml")
    continue()
  endif()
  if(NOT TARGET stereovp_gen_${_config})
    stereovp_generate_soc(${_config})
  endif()
  list(APPEND _fw_configs ${_config})
  list(APPEND _fw_deps stereovp_gen_${_config})
endforeach()
set(STEREOVP_FIRMWARE_CONFIGS "${_fw_configs}" CACHE INTERNAL "configs the firmware is built for")
set(STEREOVP_FIRMWARE_DIR "${CMAKE_BINARY_DIR}/sw/apps" CACHE INTERNAL "firmware ELF directory")

string(REPLACE ";" "|" _fw_configs_arg "${_fw_configs}")
ExternalProject_Add(stereovp_firmware
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
  BINARY_DIR "${CMAKE_BINARY_DIR}/sw"
  LIST_SEPARATOR "|"
  CMAKE_ARGS
    "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/aarch64-toolchain.cmake"
    "-DCMAKE_BUILD_TYPE=Release"
    "-DSTEREOVP_GEN_DIR=${CMAKE_BINARY_DIR}/gen"
    "-DSTEREOVP_FIRMWARE_CONFIGS=${_fw_configs_arg}"
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  DEPENDS ${_fw_deps})

# The SDK (cmake --install): BSP, drivers, linker script, the generated headers
# of every firmware config, the CMake package and a Makefile fragment, all
# under <prefix>/share/stereovp-sdk (docs/FIRMWARE.md).
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/firmware_flags.cmake")
set(_sdk share/stereovp-sdk)
install(DIRECTORY bsp drivers lib DESTINATION ${_sdk}
  FILES_MATCHING PATTERN "*.c" PATTERN "*.h" PATTERN "*.S" PATTERN "*.ld")
install(FILES cmake/firmware.cmake cmake/firmware_flags.cmake cmake/aarch64-toolchain.cmake
              cmake/stereovp-sdkConfig.cmake
  DESTINATION ${_sdk}/cmake)
foreach(_config IN LISTS _fw_configs)
  install(DIRECTORY "${CMAKE_BINARY_DIR}/gen/${_config}/include" DESTINATION ${_sdk}/gen/${_config})
endforeach()
install(DIRECTORY sdk/example DESTINATION ${_sdk})
set(STEREOVP_PICOLIBC_SPECS "/usr/lib/picolibc/aarch64-linux-gnu/picolibc.specs")
foreach(_list STEREOVP_FW_ARCH_FLAGS STEREOVP_FW_OPT_FLAGS STEREOVP_FW_LINK_FLAGS STEREOVP_FW_BSP_SOURCES)
  list(JOIN ${_list} " " ${_list})
endforeach()
configure_file(cmake/stereovp.mk.in "${CMAKE_BINARY_DIR}/sw-sdk/stereovp.mk" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/sw-sdk/stereovp.mk" DESTINATION ${_sdk})

# Static checks of the built ELFs (tests/sw/check_firmware_elf.cmake).
if(BUILD_TESTING)
  find_program(STEREOVP_AARCH64_READELF aarch64-linux-gnu-readelf)
  find_program(STEREOVP_AARCH64_NM aarch64-linux-gnu-nm)
  find_program(STEREOVP_AARCH64_OBJDUMP aarch64-linux-gnu-objdump)
  add_test(NAME sw.firmware_elf_layout
    COMMAND ${CMAKE_COMMAND} "-DDIR=${STEREOVP_FIRMWARE_DIR}"
            "-DREADELF=${STEREOVP_AARCH64_READELF}" "-DNM=${STEREOVP_AARCH64_NM}"
            "-DOBJDUMP=${STEREOVP_AARCH64_OBJDUMP}"
            -P "${PROJECT_SOURCE_DIR}/tests/sw/check_firmware_elf.cmake")
  set_tests_properties(sw.firmware_elf_layout PROPERTIES LABELS sw)
  # The installed SDK builds an app outside the tree (CMake and make) that runs on the VP.
  add_test(NAME sw.sdk_out_of_tree
    COMMAND ${CMAKE_COMMAND} "-DBUILD=${CMAKE_BINARY_DIR}" "-DWORK=${CMAKE_BINARY_DIR}/sdk-test"
            "-DSTEREOVP=$<TARGET_FILE:stereovp>" "-DSOURCE=${PROJECT_SOURCE_DIR}"
            -P "${PROJECT_SOURCE_DIR}/tests/sw/sdk_out_of_tree.cmake")
  set_tests_properties(sw.sdk_out_of_tree PROPERTIES LABELS sw TIMEOUT 300)
endif()
