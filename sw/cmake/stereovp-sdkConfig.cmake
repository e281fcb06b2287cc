# find_package(stereovp-sdk): build firmware for stereovp SoCs outside the tree.
#
#   cmake -S app -B build -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=<prefix>/share/stereovp-sdk/cmake/aarch64-toolchain.cmake \
#         -DCMAKE_PREFIX_PATH=<prefix>
#
#   find_package(stereovp-sdk REQUIRED)
#   stereovp_firmware(myapp CONFIG zu9eg SOURCES main.c)   # -> build/apps/myapp.elf
#
# Sets STEREOVP_SDK_DIR (BSP, drivers, linker script), STEREOVP_GEN_DIR (the
# generated soc.h / soc_memory.ld per config) and STEREOVP_SDK_CONFIGS (the
# configs installed).
get_filename_component(STEREOVP_SDK_DIR "${CMAKE_CURRENT_LIST_DIR}" DIRECTORY)
if(NOT CMAKE_C_COMPILER MATCHES "aarch64")
  message(FATAL_ERROR "stereovp-sdk builds AArch64 firmware: configure with "
                      "-DCMAKE_TOOLCHAIN_FILE=${STEREOVP_SDK_DIR}/cmake/aarch64-toolchain.cmake")
endif()
set(STEREOVP_GEN_DIR "${STEREOVP_SDK_DIR}/gen")
file(GLOB _configs LIST_DIRECTORIES true RELATIVE "${STEREOVP_GEN_DIR}" "${STEREOVP_GEN_DIR}/*")
set(STEREOVP_SDK_CONFIGS ${_configs})
include("${STEREOVP_SDK_DIR}/cmake/firmware.cmake")
set(stereovp-sdk_FOUND TRUE)
