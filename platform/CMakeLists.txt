# The model libraries register their types from static initialisers
# (STEREOVP_REGISTER_MODEL), so they are linked whole: nothing else refers to
# those objects and a plain static link would drop them.
set(_model_libraries stereovp_mem stereovp_periph stereovp_dma stereovp_accel)
stereovp_add_component(platform
  SOURCES config.cpp units.cpp platform.cpp simulation.cpp report.cpp image_io.cpp pipeline_report.cpp
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_cpu stereovp_bus stereovp_stream stereovp_common
       "$<LINK_LIBRARY:WHOLE_ARCHIVE,${_model_libraries}>"
       opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(stereovp_platform PRIVATE
  STEREOVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STEREOVP_PYTHON="${STEREOVP_GEN_PYTHON}")

add_executable(stereovp main.cpp)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp PRIVATE stereovp_platform stereovp_eval stereovp_calibrate CLI11::CLI11)
