# Accuracy metric (bad-1, bad-2, density): one implementation for every user.
stereovp_add_component(eval
  SOURCES eval.cpp
  DEPS opencv_core opencv_imgproc opencv_imgcodecs)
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
