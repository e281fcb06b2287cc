# Bit-exact integer kernels of the census pipeline: no SystemC, no OpenCV.
stereovp_add_component(kernels
  SOURCES
    mean_filter.cpp
    census.cpp
    correlation.cpp
    validation.cpp
    median_filter.cpp
    pipeline.cpp)

# The loops are written for the auto-vectoriser, which GCC runs fully only at
# -O3; keep that even in RelWithDebInfo builds (the VP's speed is these loops).
target_compile_options(stereovp_kernels PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
