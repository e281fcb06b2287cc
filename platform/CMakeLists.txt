stereovp_add_component(platform
  SOURCES config.cpp units.cpp platform.cpp builtin_models.cpp simulation.cpp report.cpp accel_models.cpp
    image_io.cpp pipeline_report.cpp trace_options.cpp
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_cpu stereovp_debug stereovp_bus stereovp_mem stereovp_periph stereovp_dma stereovp_stream stereovp_accel
       opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(stereovp_platform PRIVATE
  STEREOVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STEREOVP_PYTHON="${STEREOVP_GEN_PYTHON}")

add_executable(stereovp main.cpp)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp PRIVATE stereovp_platform stereovp_eval CLI11::CLI11)
