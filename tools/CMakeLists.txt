# Accuracy metrics (bad-1, bad-2, density; PCM of disparity events) and the
# event-SAD reference baseline: one implementation for every user.
stereovp_add_component(eval
  SOURCES eval.cpp pfm.cpp pcm.cpp event_sad.cpp
  DEPS stereovp_aer opencv_core opencv_imgproc opencv_imgcodecs)
# Linked into the dlopen'ed module stereovp_opencv as well.
set_target_properties(stereovp_eval PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(stereovp-eval eval_main.cpp)
target_link_libraries(stereovp-eval PRIVATE stereovp_eval)
target_compile_options(stereovp-eval PRIVATE ${STEREOVP_WARNINGS})

# Golden census pipeline output of one image pair (tests/integration/test_census.py, bench).
add_executable(stereovp-census-reference census_reference.cpp)
target_include_directories(stereovp-census-reference PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp-census-reference PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp-census-reference PRIVATE stereovp_kernels opencv_core opencv_imgcodecs)

# The calibration block's C conversions (sw/lib/stereo_calibration.c), the
# firmware's own code, compiled for the host too so that tools and tests
# convert exactly as the firmware does.
add_library(stereovp_calibration_block STATIC ${PROJECT_SOURCE_DIR}/sw/lib/stereo_calibration.c)
target_include_directories(stereovp_calibration_block PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sw)
target_compile_options(stereovp_calibration_block PRIVATE ${STEREOVP_WARNINGS})

# `stereovp calibrate`: stereo calibration from chessboard pairs (OpenCV calib3d).
stereovp_add_component(calibrate
  SOURCES calibrate.cpp
  DEPS stereovp_calibration_block opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
# Both linked into the dlopen'ed module stereovp_opencv.
set_target_properties(stereovp_calibrate stereovp_calibration_block PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Golden output of the thesis system on one pair (tests/integration/test_xf_stereo.py, bench).
add_executable(stereovp-xf-reference xf_reference.cpp)
target_include_directories(stereovp-xf-reference PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp-xf-reference PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp-xf-reference PRIVATE stereovp_kernels stereovp_calibration_block opencv_core opencv_imgcodecs)

# Golden output of the ADSW design (seed 002) on one pair (tests/integration/test_adsw.py, bench/adsw_aloe.py).
add_executable(stereovp-adsw-reference adsw_reference.cpp)
target_include_directories(stereovp-adsw-reference PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp-adsw-reference PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp-adsw-reference PRIVATE stereovp_kernels opencv_core opencv_imgcodecs)

# Golden output of the cross-based design (seed 003) on one pair (tests/integration/test_crossb.py, bench/adsw_aloe.py).
add_executable(stereovp-crossb-reference crossb_reference.cpp)
target_include_directories(stereovp-crossb-reference PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(stereovp-crossb-reference PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp-crossb-reference PRIVATE stereovp_kernels opencv_core opencv_imgcodecs)
