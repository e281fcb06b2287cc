# The firmware's memset/memcpy/memmove (sw/bsp/mem.c) are plain C: compiled
# for the host under other names, so the test can compare them with the host
# libc's, which keep theirs.
add_library(stereovp_bsp_mem_host OBJECT ${PROJECT_SOURCE_DIR}/sw/bsp/mem.c)
target_compile_definitions(stereovp_bsp_mem_host PRIVATE
  memset=bsp_memset memcpy=bsp_memcpy memmove=bsp_memmove)
target_compile_options(stereovp_bsp_mem_host PRIVATE ${STEREOVP_WARNINGS})
target_compile_features(stereovp_bsp_mem_host PRIVATE c_std_11)
target_link_libraries(stereovp_bsp_mem_host PRIVATE stereovp_instrumentation)
stereovp_add_gtest(bsp_mem_test SOURCES bsp_mem_test.cpp $<TARGET_OBJECTS:stereovp_bsp_mem_host>
  DEPS stereovp_instrumentation LABELS unit)
