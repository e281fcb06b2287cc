# Verilated models of generated block RTL, built at build time.
#
#   stereovp_verilate_instance(TARGET CONFIG INSTANCE)
#     A static library TARGET holding the Verilated model (C++ prefix Vblk) of
#     instance INSTANCE of the generated SoC CONFIG (target stereovp_gen_CONFIG,
#     output build/gen/CONFIG, see stereovp_generate_soc):
#     its module and parameters come from gen's rtl/params/<INSTANCE>.vc, its
#     sources from rtl/files.f. Sets TARGET_PARAMS to the .vc file's path.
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

function(stereovp_verilate_instance target config instance)
  set(_gen ${CMAKE_BINARY_DIR}/gen/${config})
  set(_rtl ${_gen}/rtl)
  set(_vc ${_rtl}/params/${instance}.vc)
  set(_mdir ${CMAKE_CURRENT_BINARY_DIR}/${target}.dir)
  add_custom_command(
    OUTPUT ${_mdir}/Vblk__ALL.a
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_mdir}
    COMMAND ${VERILATOR_BIN} --cc --build -j 1 -O3 -Wno-fatal --prefix Vblk --Mdir ${_mdir}
            -f ${_vc} -F ${_rtl}/files.f
    DEPENDS ${_gen}/include/soc.h
    COMMENT "Verilating ${instance} of ${config}"
    VERBATIM)
  add_custom_target(${target}_verilate DEPENDS ${_mdir}/Vblk__ALL.a)
  add_dependencies(${target}_verilate stereovp_gen_${config})
  add_library(${target} STATIC IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION ${_mdir}/Vblk__ALL.a)
  file(MAKE_DIRECTORY ${_mdir})
  target_include_directories(${target} INTERFACE ${_mdir})
  target_link_libraries(${target} INTERFACE stereovp_verilated)
  add_dependencies(${target} ${target}_verilate)
  set(${target}_PARAMS ${_vc} PARENT_SCOPE)
endfunction()
