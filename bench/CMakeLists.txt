# Benchmarks (Google Benchmark) and side-by-side comparisons.

# Census pipeline kernels at 640x480 (Aloe), whole and per block, beside OpenCV.
add_executable(kernels_bench kernels_bench.cpp)
target_include_directories(kernels_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(kernels_bench PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(kernels_bench PRIVATE stereovp_kernels benchmark::benchmark
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)

# Accuracy and time of the kernels, StereoBM and StereoSGBM on Aloe, one run.
add_executable(accuracy_aloe accuracy_aloe.cpp)
target_include_directories(accuracy_aloe PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(accuracy_aloe PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(accuracy_aloe PRIVATE stereovp_kernels stereovp_eval
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)

# DMA + interconnect model speed: 64 MiB looped back in 4 KiB bursts (docs/PERFORMANCE.md, DMA).
add_executable(dma_loopback_bench dma_loopback_bench.cpp)
target_include_directories(dma_loopback_bench PRIVATE ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
target_compile_options(dma_loopback_bench PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(dma_loopback_bench PRIVATE stereovp_dma stereovp_mem)

# ISS throughput: compute_loop and store_loop on the VP beside bare Unicorn, one run (docs/PERFORMANCE.md, ISS).
add_executable(iss_bench iss_bench.cpp)
target_include_directories(iss_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(iss_bench PRIVATE ${STEREOVP_WARNINGS})
target_compile_definitions(iss_bench PRIVATE STEREOVP_BIN="$<TARGET_FILE:stereovp>"
  STEREOVP_FIRMWARE="${STEREOVP_FIRMWARE_DIR}" STEREOVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STEREOVP_UNICORN_VERSION="${STEREOVP_UNICORN_VERSION}")
target_link_libraries(iss_bench PRIVATE stereovp_cpu benchmark::benchmark nlohmann_json::nlohmann_json)
add_dependencies(iss_bench stereovp stereovp_firmware)

# The XfOpenCV block kernels at 1920x1080, 160 disparities, beside OpenCV (docs/PERFORMANCE.md).
add_executable(xf_kernels_bench xf_kernels_bench.cpp)
target_include_directories(xf_kernels_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(xf_kernels_bench PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(xf_kernels_bench PRIVATE stereovp_kernels stereovp_calibration_block benchmark::benchmark
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)

# OpenCV's peer of the VP's matcher on the same pair: time, accuracy, agreement (bench/xf_speed.py, xf_aloe.py).
add_executable(xf_peer xf_peer.cpp)
target_include_directories(xf_peer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(xf_peer PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(xf_peer PRIVATE stereovp_eval opencv_core opencv_imgcodecs opencv_calib3d)

# Event-camera stereo (issue 12): the spiking network and the event-SAD
# baseline on the dynamic RDS and Aloe saccades, PCM side by side (docs/FIDELITY.md).
add_executable(event_stereo event_stereo.cpp)
target_include_directories(event_stereo PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(event_stereo PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(event_stereo PRIVATE stereovp_kernels stereovp_eval opencv_core opencv_imgproc opencv_imgcodecs)

# The spiking_stereo block model's wall time per event beside the plain kernel (issue 12 item 5, docs/PERFORMANCE.md).
add_executable(spiking_stereo_vp spiking_stereo_vp.cpp)
target_include_directories(spiking_stereo_vp PRIVATE ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
target_compile_options(spiking_stereo_vp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(spiking_stereo_vp PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,stereovp_accel>" stereovp_kernels)

# The DVS event source model's speed: 1 M RDS events through its streams (docs/PERFORMANCE.md).
add_executable(dvs_source_bench dvs_source_bench.cpp)
target_include_directories(dvs_source_bench PRIVATE ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
target_compile_options(dvs_source_bench PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(dvs_source_bench PRIVATE stereovp_periph)
