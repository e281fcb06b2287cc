# Fuzz harnesses (docs/RELIABILITY.md). One libFuzzer entry point per input
# class; seed corpora in corpus/<harness>/.
#
# STEREOVP_FUZZ (clang): fuzz_<name> is a libFuzzer binary and ctest fuzz.<name>
# (label fuzz) fuzzes for STEREOVP_FUZZ_SECONDS on a scratch copy of the seeds.
# Otherwise the same harness links a replay main, and ctest fuzz_replay.<name>
# (label unit) runs every seed once: the corpora are a regression test of every
# build (a gcc STEREOVP_SANITIZE one included; with STEREOVP_FUZZ, libFuzzer
# runs the seeds first).
#
# The harnesses live in build/bin: stereovp finds its image module and its
# validator relative to its executable (platform/install_layout.h), and so do
# they, in the same build/lib and build/share.
set(STEREOVP_FUZZ_SECONDS 60 CACHE STRING "seconds of fuzzing per harness in ctest -L fuzz")
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_custom_target(stereovp_fuzzers)

function(stereovp_add_fuzzer name)
  cmake_parse_arguments(ARG "" "CONFIG" "SOURCES;DEPS;USES" ${ARGN})
  if(NOT ARG_CONFIG)
    set(ARG_CONFIG ${PROJECT_SOURCE_DIR}/configs/census_640x480.yaml)
  endif()
  set(target fuzz_${name})
  if(STEREOVP_FUZZ)
    add_executable(${target} ${ARG_SOURCES} sc_main_unused.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${ARG_SOURCES} sc_main_unused.cpp replay_main.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR} ${STEREOVP_GEN_CXX_DIR})
  target_compile_options(${target} PRIVATE ${STEREOVP_WARNINGS})
  target_compile_definitions(${target} PRIVATE
    STEREOVP_FUZZ_CONFIG="${ARG_CONFIG}")
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  if(ARG_USES)
    add_dependencies(${target} ${ARG_USES})
  endif()
  add_dependencies(stereovp_fuzzers ${target})
  if(STEREOVP_FUZZ)
    # New inputs go to a scratch corpus in the build tree, so the seeds in
    # the source tree stay as committed; crashes are written there too.
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    add_test(NAME fuzz.${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
        $<TARGET_FILE:${target}> ${_corpus}/${name} ${_work} ${STEREOVP_FUZZ_SECONDS})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    add_test(NAME fuzz_replay.${name} COMMAND ${target} ${_corpus}/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit)
  endif()
endfunction()

stereovp_add_fuzzer(elf SOURCES elf_fuzzer.cpp DEPS stereovp_cpu)
stereovp_add_fuzzer(semihosting SOURCES semihosting_fuzzer.cpp DEPS stereovp_cpu)
stereovp_add_fuzzer(image SOURCES image_fuzzer.cpp DEPS stereovp_platform opencv_core USES stereovp_opencv)
stereovp_add_fuzzer(register_space SOURCES register_space_fuzzer.cpp
  DEPS stereovp_platform stereovp_sc_test_support USES stereovp_python_package)
# The same harness on the event-camera SoC (the DVS source and the spiking network).
stereovp_add_fuzzer(register_space_events SOURCES register_space_fuzzer.cpp
  CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/events_soc.yaml
  DEPS stereovp_platform stereovp_sc_test_support USES stereovp_python_package)

# The validator (Python): an in-process mutator over the configs and bad configs.
if(STEREOVP_FUZZ)
  add_test(NAME fuzz.validator
    COMMAND ${STEREOVP_GEN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validator_fuzz.py
      --seconds ${STEREOVP_FUZZ_SECONDS} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/work/validator
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.validator PROPERTIES LABELS fuzz TIMEOUT 900)
else()
  add_test(NAME fuzz_replay.validator
    COMMAND ${STEREOVP_GEN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validator_fuzz.py --replay
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_replay.validator PROPERTIES LABELS unit)
endif()
