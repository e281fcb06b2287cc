stereovp_add_gtest(eval_test
  SOURCES eval_test.cpp
  DEPS stereovp_eval opencv_imgcodecs
  LABELS tools unit)
