# Firmware build helpers, used inside the cross-compiling sw/ project and by
# the installed SDK (find_package(stereovp-sdk), sw/cmake/stereovp-sdkConfig.cmake).
#
#   stereovp_firmware(NAME CONFIG <config> SOURCES <src>... [DEFINES <def>...])
#
# builds ${CMAKE_BINARY_DIR}/apps/NAME.elf for SoC config <config>: compiled
# against ${STEREOVP_GEN_DIR}/<config>/include/soc.h and linked with
# bsp/stereovp.ld, which INCLUDEs soc_memory.ld from the same directory.
# A firmware whose config has not been generated is skipped with a message
# (e.g. a config that does not exist yet).

set(STEREOVP_FW_WARNINGS -Wall -Wextra -Werror)
get_filename_component(STEREOVP_FW_SW_DIR "${CMAKE_CURRENT_LIST_DIR}" DIRECTORY)

include("${CMAKE_CURRENT_LIST_DIR}/firmware_flags.cmake")
list(JOIN STEREOVP_FW_OPT_FLAGS " " _opt)
set(CMAKE_C_FLAGS_RELEASE "${_opt}")
set(CMAKE_ASM_FLAGS_RELEASE "-g")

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

# Object library stereovp_bsp_<config>: BSP and drivers, compiled once per config.
function(stereovp_firmware_bsp config)
  set(target stereovp_bsp_${config})
  if(TARGET ${target})
    return()
  endif()
  list(TRANSFORM STEREOVP_FW_BSP_SOURCES PREPEND "${STEREOVP_FW_SW_DIR}/" OUTPUT_VARIABLE _sources)
  add_library(${target} OBJECT ${_sources})
  target_include_directories(${target} PUBLIC
    "${STEREOVP_FW_SW_DIR}"
    "${STEREOVP_GEN_DIR}/${config}/include")
  target_compile_options(${target} PRIVATE ${STEREOVP_FW_WARNINGS})
  target_compile_features(${target} PUBLIC c_std_11)
endfunction()

function(stereovp_firmware name)
  cmake_parse_arguments(ARG "" "CONFIG" "SOURCES;DEFINES" ${ARGN})
  if(NOT ARG_CONFIG OR NOT ARG_SOURCES)
    message(FATAL_ERROR "stereovp_firmware(${name}): CONFIG and SOURCES are required")
  endif()
  stereovp_firmware_config_available(${ARG_CONFIG} _available)
  if(NOT _available)
    message(STATUS "firmware ${name}: skipped, no generated headers for config '${ARG_CONFIG}' in ${STEREOVP_GEN_DIR}")
    return()
  endif()
  stereovp_firmware_bsp(${ARG_CONFIG})

  set(_include "${STEREOVP_GEN_DIR}/${ARG_CONFIG}/include")
  set(_script "${STEREOVP_FW_SW_DIR}/bsp/stereovp.ld")
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:stereovp_bsp_${ARG_CONFIG}>)
  target_include_directories(${name} PRIVATE "${STEREOVP_FW_SW_DIR}" "${_include}")
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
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
