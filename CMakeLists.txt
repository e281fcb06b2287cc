cmake_minimum_required(VERSION 3.25)
project(stereovp VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc)
# Firmware symbols and line info (elfutils), disassembly for --trace-insn.
pkg_check_modules(LibDw REQUIRED IMPORTED_TARGET libdw libelf)
pkg_check_modules(Capstone REQUIRED IMPORTED_TARGET capstone)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(CTest)
include(cmake/stereovp.cmake)
include(cmake/unicorn.cmake)
include(cmake/verilator.cmake)

# Generated C++ register definitions (one header per catalog block type).
add_subdirectory(gen)
add_subdirectory(models)
add_subdirectory(platform)
add_subdirectory(tools)
# The host side of sw/ (ExternalProject, install rules, tests) gets its own
# binary dir: build/sw is the cross build's.
add_subdirectory(sw ${CMAKE_BINARY_DIR}/sw-host)
add_subdirectory(tests)
option(STEREOVP_BENCH "build the benchmarks (bench/)" ON)
if(STEREOVP_BENCH)
  add_subdirectory(bench)
endif()
