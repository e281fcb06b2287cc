# Bit-exact integer kernels: no SystemC, no OpenCV. A kernel named after its
# catalog type (models/kernels/<type>.cpp) is found by that name; the shared
# ones (used by several blocks or by the frame pipeline) are listed.
stereovp_catalog_sources(_type_kernels ${CMAKE_CURRENT_SOURCE_DIR} .cpp)
stereovp_add_component(kernels
  SOURCES
    census.cpp
    correlation.cpp
    simd.cpp
    validation.cpp
    pipeline.cpp
    ${_type_kernels})

# The loops are written for the auto-vectoriser, which GCC runs fully only at
# -O3; keep that even in RelWithDebInfo builds (the VP's speed is these loops).
target_compile_options(stereovp_kernels PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
