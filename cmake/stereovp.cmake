# Helpers used by every component's CMakeLists.txt, defined once here.

set(STEREOVP_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# stereovp_add_component(NAME SOURCES ... [DEPS ...])
# A static library stereovp_<NAME> rooted at the repository top, so includes
# read "models/cpu/cpu.h" wherever they are used.
function(stereovp_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(stereovp_${name} STATIC ${ARG_SOURCES})
  target_include_directories(stereovp_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
  target_compile_options(stereovp_${name} PRIVATE ${STEREOVP_WARNINGS})
  target_link_libraries(stereovp_${name} PUBLIC ${ARG_DEPS})
  add_dependencies(stereovp_${name} stereovp_gen_cxx)
endfunction()

# stereovp_add_gtest(NAME SOURCES ... [DEPS ...] [LABELS ...] [SYSTEMC])
# SYSTEMC: the test links SystemC, whose library calls sc_main (tests/support's
# main sets up and runs it), and the SystemC bench helpers of tests/support.
# Each TEST then runs in its own process under ctest, since SystemC cannot
# elaborate twice in one process.
function(stereovp_add_gtest name)
  cmake_parse_arguments(ARG "SYSTEMC" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
  target_compile_options(${name} PRIVATE ${STEREOVP_WARNINGS})
  if(ARG_SYSTEMC)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} stereovp_sc_gtest_main stereovp_sc_test_support)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# stereovp_catalog_sources(OUT_VAR DIR SUFFIX)
# The files DIR/<type>SUFFIX that exist, for every catalog type: a block
# type's model, kernel and tests are found by its name (gen/blocks/<type>.yaml),
# so adding one needs no edit here or in the folders' lists.
function(stereovp_catalog_sources out_var dir suffix)
  set(_found)
  foreach(_type IN LISTS STEREOVP_CATALOG_TYPES)
    if(EXISTS ${dir}/${_type}${suffix})
      list(APPEND _found ${dir}/${_type}${suffix})
    endif()
  endforeach()
  set(${out_var} ${_found} PARENT_SCOPE)
endfunction()

include(GoogleTest)
