# The model libraries register their types from static initialisers
# (STEREOVP_REGISTER_MODEL), so they are linked whole: nothing else refers to
# those objects and a plain static link would drop them.
set(_model_libraries stereovp_mem stereovp_periph stereovp_dma stereovp_accel)
if(TARGET stereovp_rtl)
  list(APPEND _model_libraries stereovp_rtl)  # the Verilated models of STEREOVP_RTL_CONFIGS
endif()
# The platform library has no OpenCV: image codecs, resizing, `eval` and
# `calibrate` live in the module stereovp_opencv, dlopen'ed on first use
# (opencv_module.h).
stereovp_add_component(platform
  SOURCES config.cpp config_cache.cpp process.cpp install_layout.cpp sha256.cpp units.cpp platform.cpp
    simulation.cpp process_clock.cpp report.cpp image_io.cpp pgm.cpp
    opencv_module.cpp output_file.cpp results.cpp pipeline_report.cpp pipeline_stages.cpp event_summary.cpp python_tool.cpp trace_options.cpp batch.cpp
    record_events.cpp
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_cpu stereovp_debug stereovp_bus stereovp_stream stereovp_common
       "$<LINK_LIBRARY:WHOLE_ARCHIVE,${_model_libraries}>" ${CMAKE_DL_LIBS})
target_compile_definitions(stereovp_platform PRIVATE STEREOVP_PYTHON="${STEREOVP_GEN_PYTHON}")

# The install layout, mirrored in the build tree (install_layout.h):
#   bin/stereovp (here: build/platform/stereovp), lib/stereovp/stereovp_opencv.so,
#   share/stereovp/python/gen (the validator and the block catalog).
add_library(stereovp_opencv MODULE opencv_codec.cpp)
target_include_directories(stereovp_opencv PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp_opencv PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp_opencv PRIVATE stereovp_eval stereovp_calibrate opencv_core opencv_imgproc opencv_imgcodecs)
set_target_properties(stereovp_opencv PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/stereovp)

# The validator package, copied whole so nothing stale survives a change in gen/.
set(_python_dir ${CMAKE_BINARY_DIR}/share/stereovp/python)
add_custom_command(
  OUTPUT ${_python_dir}/gen/.copied
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_python_dir}/gen
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/gen -DDST=${_python_dir}/gen
          -P ${PROJECT_SOURCE_DIR}/cmake/copy_python_package.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${_python_dir}/gen/.copied
  DEPENDS ${STEREOVP_GEN_PACKAGE_FILES} ${PROJECT_SOURCE_DIR}/cmake/copy_python_package.cmake
  COMMENT "Packaging the config validator into share/stereovp/python"
  VERBATIM)
add_custom_target(stereovp_python_package DEPENDS ${_python_dir}/gen/.copied)

add_executable(stereovp main.cpp)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_compile_definitions(stereovp PRIVATE STEREOVP_VERSION="${PROJECT_VERSION}"
  STEREOVP_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(stereovp PRIVATE stereovp_platform CLI11::CLI11)
add_dependencies(stereovp stereovp_opencv stereovp_python_package)
# Not position independent: the statically linked Unicorn's ~45k relative
# relocations would otherwise be applied (and their pages copied) at every start.
include(CheckPIESupported)
check_pie_supported(LANGUAGES CXX)
set_target_properties(stereovp PROPERTIES POSITION_INDEPENDENT_CODE OFF)

install(TARGETS stereovp RUNTIME DESTINATION bin)
install(TARGETS stereovp_opencv LIBRARY DESTINATION lib/stereovp)
install(DIRECTORY ${_python_dir}/gen DESTINATION share/stereovp/python
  PATTERN "__pycache__" EXCLUDE PATTERN ".copied" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION share/stereovp)
