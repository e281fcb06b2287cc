# stereovp firmware (bare-metal AArch64, picolibc).
#
# Two ways in:
#  * standalone cross project (what actually compiles the firmware):
#      cmake -S sw -B build/sw -G Ninja \
#            -DCMAKE_TOOLCHAIN_FILE=sw/cmake/aarch64-toolchain.cmake \
#            -DSTEREOVP_GEN_DIR=<dir holding <config>/include/soc.h>
#    ELFs land in <build>/apps/<name>.elf.
#  * add_subdirectory(sw) from the host project: cmake/host.cmake wraps the
#    standalone project in ExternalProject `stereovp_firmware`.
cmake_minimum_required(VERSION 3.25)

if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/host.cmake)
  return()
endif()

project(stereovp_firmware LANGUAGES C ASM)

if(NOT CMAKE_C_COMPILER MATCHES "aarch64")
  message(FATAL_ERROR "sw/ is a cross build: configure it with -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/aarch64-toolchain.cmake")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(STEREOVP_GEN_DIR "" CACHE PATH "Generator output: <dir>/<config>/include/{soc.h,soc_memory.ld}")
if(NOT STEREOVP_GEN_DIR)
  message(FATAL_ERROR "set STEREOVP_GEN_DIR to the generator's output directory")
endif()

include(cmake/firmware.cmake)
add_subdirectory(apps)
