# Helpers used by every component's CMakeLists.txt, defined once here.

set(STEREOVP_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# Sanitized and fuzzing builds (docs/RELIABILITY.md). Every component links
# stereovp_instrumentation PUBLIC, so each executable that uses one is compiled
# and linked with the same flags.
option(STEREOVP_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STEREOVP_FUZZ "build the libFuzzer harnesses of tests/fuzz (clang only; implies STEREOVP_SANITIZE)" OFF)
add_library(stereovp_instrumentation INTERFACE)
if(STEREOVP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STEREOVP_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  set(STEREOVP_SANITIZE ON)
  # Coverage feedback for libFuzzer from every component; the harnesses add the fuzzer's main.
  target_compile_options(stereovp_instrumentation INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(STEREOVP_SANITIZE)
  set(_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_compile_options(stereovp_instrumentation INTERFACE ${_sanitizers} -fno-omit-frame-pointer)
  # Debian's gcc links with --as-needed by default but drops it under
  # -fsanitize; the link of the SystemC/OpenCV executables relies on it.
  target_link_options(stereovp_instrumentation INTERFACE ${_sanitizers} -Wl,--as-needed)
  # The sanitizers' default options (halt on the first report, no leak check),
  # in executables only: the platform links the model libraries whole, and a
  # copy in each would be defined again.
  target_sources(stereovp_instrumentation INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_CURRENT_LIST_DIR}/sanitizer_options.cpp>)
endif()

# stereovp_add_component(NAME SOURCES ... [DEPS ...])
# A static library stereovp_<NAME> rooted at the repository top, so includes
# read "models/cpu/cpu.h" wherever they are used.
function(stereovp_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(stereovp_${name} STATIC ${ARG_SOURCES})
  target_include_directories(stereovp_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
  target_compile_options(stereovp_${name} PRIVATE ${STEREOVP_WARNINGS})
  target_link_libraries(stereovp_${name} PUBLIC ${ARG_DEPS} stereovp_instrumentation)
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
