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
pkg_check_modules(Unicorn REQUIRED IMPORTED_TARGET unicorn)
# Unicorn linked statically when its archive is there (libunicorn-dev ships one):
# the shared library binds ~37k symbol relocations at load time (BIND_NOW), which
# was most of stereovp's time before main (docs/PERFORMANCE.md, Start-up).
find_library(STEREOVP_UNICORN_ARCHIVE libunicorn.a HINTS ${Unicorn_LIBRARY_DIRS})
find_package(Threads REQUIRED)
add_library(stereovp_unicorn INTERFACE)
if(STEREOVP_UNICORN_ARCHIVE)
  target_include_directories(stereovp_unicorn INTERFACE ${Unicorn_INCLUDE_DIRS})
  target_link_libraries(stereovp_unicorn INTERFACE ${STEREOVP_UNICORN_ARCHIVE} Threads::Threads m)
else()
  target_link_libraries(stereovp_unicorn INTERFACE PkgConfig::Unicorn)
endif()
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(CTest)
include(cmake/stereovp.cmake)

# Generated C++ register definitions (one header per catalog block type).
add_subdirectory(gen)
add_subdirectory(models)
add_subdirectory(platform)
add_subdirectory(tools)
add_subdirectory(sw)
add_subdirectory(tests)
add_subdirectory(bench)
