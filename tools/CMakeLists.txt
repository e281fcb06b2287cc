# Accuracy metric (bad-1, bad-2, density): one implementation for every user.
stereovp_add_component(eval
  SOURCES eval.cpp
  DEPS opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(stereovp-eval eval_main.cpp)
target_link_libraries(stereovp-eval PRIVATE stereovp_eval)
target_compile_options(stereovp-eval PRIVATE ${STEREOVP_WARNINGS})
