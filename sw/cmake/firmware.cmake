# Firmware build helpers (used inside the cross-compiling sw/ project).
#
#   stereovp_firmware(NAME CONFIG <config> SOURCES <src>... [DEFINES <def>...] [EL 1|3])
#
# builds ${CMAKE_BINARY_DIR}/apps/NAME.elf for SoC config <config>, with the
# BSP running the application at EL 1 (default) or 3 (bsp/bsp_el.h): compiled
# against ${STEREOVP_GEN_DIR}/<config>/include/soc.h and linked with
# bsp/stereovp.ld, which INCLUDEs soc_memory.ld from the same directory.
# A firmware whose config has not been generated is skipped with a message
# (e.g. a config that does not exist yet).

set(STEREOVP_FW_WARNINGS -Wall -Wextra -Werror)
get_filename_component(STEREOVP_FW_SW_DIR "${CMAKE_CURRENT_LIST_DIR}" DIRECTORY)

set(STEREOVP_FW_BSP_SOURCES
    bsp/start.S
    bsp/vectors.S
    bsp/args.c
    bsp/command_line.c
    bsp/console.c
    bsp/exception.c
    bsp/exit.c
    drivers/uart/uart.c
    drivers/gic/gic.c
    drivers/timer/timer.c
    drivers/axidma/axidma.c
    drivers/hls/hls.c
    lib/options.c)

# True if the generated headers for `config` are available.
function(stereovp_firmware_config_available config out_var)
  set(_ok FALSE)
  if(EXISTS "${STEREOVP_GEN_DIR}/${config}/include/soc.h"
     AND EXISTS "${STEREOVP_GEN_DIR}/${config}/include/soc_memory.ld")
    if(NOT DEFINED STEREOVP_FIRMWARE_CONFIGS OR config IN_LIST STEREOVP_FIRMWARE_CONFIGS)
      set(_ok TRUE)
    endif()
  endif()
  set(${out_var} ${_ok} PARENT_SCOPE)
endfunction()

# Object library stereovp_bsp_<config>[_el3]: BSP and drivers, compiled once per config and EL.
function(stereovp_firmware_bsp config el target_var)
  set(target stereovp_bsp_${config})
  if(NOT el EQUAL 1)
    string(APPEND target "_el${el}")
  endif()
  set(${target_var} ${target} PARENT_SCOPE)
  if(TARGET ${target})
    return()
  endif()
  list(TRANSFORM STEREOVP_FW_BSP_SOURCES PREPEND "${STEREOVP_FW_SW_DIR}/" OUTPUT_VARIABLE _sources)
  add_library(${target} OBJECT ${_sources})
  target_include_directories(${target} PUBLIC
    "${STEREOVP_FW_SW_DIR}"
    "${STEREOVP_GEN_DIR}/${config}/include")
  target_compile_options(${target} PRIVATE ${STEREOVP_FW_WARNINGS})
  target_compile_definitions(${target} PRIVATE BSP_EL=${el})
  target_compile_features(${target} PUBLIC c_std_11)
endfunction()

function(stereovp_firmware name)
  cmake_parse_arguments(ARG "" "CONFIG;EL" "SOURCES;DEFINES" ${ARGN})
  if(NOT ARG_EL)
    set(ARG_EL 1)
  endif()
  if(NOT ARG_EL MATCHES "^[13]$")
    message(FATAL_ERROR "stereovp_firmware(${name}): EL must be 1 or 3, got '${ARG_EL}'")
  endif()
  if(NOT ARG_CONFIG OR NOT ARG_SOURCES)
    message(FATAL_ERROR "stereovp_firmware(${name}): CONFIG and SOURCES are required")
  endif()
  stereovp_firmware_config_available(${ARG_CONFIG} _available)
  if(NOT _available)
    message(STATUS "firmware ${name}: skipped, no generated headers for config '${ARG_CONFIG}' in ${STEREOVP_GEN_DIR}")
    return()
  endif()
  stereovp_firmware_bsp(${ARG_CONFIG} ${ARG_EL} _bsp)

  set(_include "${STEREOVP_GEN_DIR}/${ARG_CONFIG}/include")
  set(_script "${STEREOVP_FW_SW_DIR}/bsp/stereovp.ld")
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:${_bsp}>)
  target_include_directories(${name} PRIVATE "${STEREOVP_FW_SW_DIR}" "${_include}")
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES} BSP_EL=${ARG_EL})
  target_compile_options(${name} PRIVATE ${STEREOVP_FW_WARNINGS})
  target_compile_features(${name} PRIVATE c_std_11)
  target_link_options(${name} PRIVATE
    "-T${_script}" "-L${_include}"
    "-Wl,--gc-sections" "-Wl,-Map=${CMAKE_BINARY_DIR}/apps/${name}.map")
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/apps"
    LINK_DEPENDS "${_script};${_include}/soc_memory.ld")
  set_property(GLOBAL APPEND PROPERTY STEREOVP_FIRMWARE_TARGETS ${name})
endfunction()
