# AER words and event files: also used by the event metric in the dlopen'ed
# OpenCV module, hence a library of its own, position independent.
stereovp_add_component(aer SOURCES aer.cpp)
set_target_properties(stereovp_aer PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Bit-exact integer kernels: no SystemC, no OpenCV. A kernel named after its
# catalog type (models/kernels/<type>.cpp) is found by that name; the shared
# ones (used by several blocks, by the frame pipeline or by the event
# sources and benchmarks) are listed.
stereovp_catalog_sources(_type_kernels ${CMAKE_CURRENT_SOURCE_DIR} .cpp)
stereovp_add_component(kernels
  SOURCES
    census.cpp
    correlation.cpp
    simd.cpp
    validation.cpp
    pipeline.cpp
    stereo_dvs.cpp
    spiking_stereo.cpp
    ${_type_kernels}
  DEPS stereovp_aer)

# The loops are written for the auto-vectoriser, which GCC runs fully only at
# -O3; keep that even in RelWithDebInfo builds (the VP's speed is these loops).
target_compile_options(stereovp_kernels PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
