# Verilated models of generated block RTL, built at build time.
#
#   stereovp_verilate_instance(CONFIG INSTANCE)
#     The static library stereovp_rtl_CONFIG_INSTANCE holding the Verilated model
#     (C++ class VCONFIG_INSTANCE, also reachable as Vblk through "rtl_model.h") of
#     instance INSTANCE of the generated SoC CONFIG (target stereovp_gen_CONFIG,
#     output build/gen/CONFIG, see stereovp_generate_soc): its module and
#     parameters come from gen's rtl/params/<INSTANCE>.vc, its sources from
#     rtl/files.f. Verilated once however many callers ask (the RTL tests and
#     the VP's RTL models share it). Sets STEREOVP_VERILATED_TARGET, _PREFIX
#     and _PARAMS (the .vc file's path).
# The Verilator runtime (verilated.cpp) is compiled once, stereovp_verilated.

find_package(verilator HINTS /usr/share/verilator)
if(NOT verilator_FOUND)
  message(STATUS "Verilator not found: no RTL tests or RTL-in-the-loop models")
  return()
endif()

add_library(stereovp_verilated STATIC
  ${VERILATOR_ROOT}/include/verilated.cpp
  ${VERILATOR_ROOT}/include/verilated_threads.cpp)
target_include_directories(stereovp_verilated SYSTEM PUBLIC
  ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(stereovp_verilated PUBLIC Threads::Threads)

function(stereovp_verilate_instance config instance)
  set(target stereovp_rtl_${config}_${instance})
  set(_prefix V${config}_${instance})
  set(_gen ${CMAKE_BINARY_DIR}/gen/${config})
  set(_rtl ${_gen}/rtl)
  set(_vc ${_rtl}/params/${instance}.vc)
  set(STEREOVP_VERILATED_TARGET ${target} PARENT_SCOPE)
  set(STEREOVP_VERILATED_PREFIX ${_prefix} PARENT_SCOPE)
  set(STEREOVP_VERILATED_PARAMS ${_vc} PARENT_SCOPE)
  if(TARGET ${target})
    return()
  endif()
  set(_mdir ${CMAKE_BINARY_DIR}/verilated/${config}_${instance})
  add_custom_command(
    OUTPUT ${_mdir}/${_prefix}__ALL.a
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_mdir}
    COMMAND ${VERILATOR_BIN} --cc --build -j 1 -O3 -Wno-fatal --prefix ${_prefix} --Mdir ${_mdir}
            -f ${_vc} -F ${_rtl}/files.f
    DEPENDS ${_gen}/include/soc.h
    COMMENT "Verilating ${instance} of ${config}"
    VERBATIM)
  add_custom_target(${target}_verilate DEPENDS ${_mdir}/${_prefix}__ALL.a)
  add_dependencies(${target}_verilate stereovp_gen_${config})
  # The testbenches name the model Vblk whatever the instance: rtl_model.h says which.
  set(_alias ${CMAKE_BINARY_DIR}/verilated/${config}_${instance}.alias)
  file(CONFIGURE OUTPUT ${_alias}/rtl_model.h
       CONTENT "#pragma once\n#include \"${_prefix}.h\"\nusing Vblk = ${_prefix};\n")
  add_library(${target} STATIC IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION ${_mdir}/${_prefix}__ALL.a)
  file(MAKE_DIRECTORY ${_mdir})
  target_include_directories(${target} INTERFACE ${_mdir} ${_alias})
  target_link_libraries(${target} INTERFACE stereovp_verilated)
  add_dependencies(${target} ${target}_verilate)
endfunction()
