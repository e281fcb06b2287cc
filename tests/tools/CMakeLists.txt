stereovp_add_gtest(eval_test
  SOURCES eval_test.cpp pcm_test.cpp event_sad_test.cpp
  DEPS stereovp_eval opencv_imgcodecs
  LABELS tools unit)

stereovp_add_gtest(calibrate_test
  SOURCES calibrate_test.cpp
  DEPS stereovp_calibrate stereovp_kernels opencv_imgcodecs opencv_imgproc opencv_calib3d
  LABELS tools unit)
