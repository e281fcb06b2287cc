# RTL in the loop: the Verilated generated RTL of the hls instances of the
# configs in STEREOVP_RTL_CONFIGS, each behind an adapter that registers it
# (rtl_model_registry.h), and the component that runs `implementation: rtl`
# entries on them (rtl_component.cpp). Verilator parameters are fixed at build
# time, so the binary carries one model per built instance.
set(STEREOVP_RTL_CONFIGS "census_640x480" CACHE STRING
  "configs (configs/<name>.yaml) whose instances with an RTL datapath are Verilated into stereovp")
if(NOT TARGET stereovp_verilated)
  message(STATUS "No Verilator: stereovp is built without RTL models (implementation: rtl entries stop with exit 2)")
  return()
endif()

set(_adapters)
set(_models)
foreach(_config IN LISTS STEREOVP_RTL_CONFIGS)
  set(_yaml ${PROJECT_SOURCE_DIR}/configs/${_config}.yaml)
  if(NOT EXISTS ${_yaml})
    message(FATAL_ERROR "STEREOVP_RTL_CONFIGS: no configs/${_config}.yaml")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_yaml})
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/rtl_instances.py ${_yaml}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE _instances RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "STEREOVP_RTL_CONFIGS: configs/${_config}.yaml: ${_err}")
  endif()
  if(NOT TARGET stereovp_gen_${_config})
    stereovp_generate_soc(${_config})
  endif()
  string(REPLACE "\n" ";" _instances "${_instances}")
  foreach(_line IN LISTS _instances)
    if(_line STREQUAL "")
      continue()
    endif()
    string(REPLACE " " ";" _f "${_line}")
    list(GET _f 0 _inst)
    list(GET _f 1 _type)
    list(GET _f 2 _streams)
    stereovp_verilate_instance(${_config} ${_inst})
    set(_out ${CMAKE_CURRENT_BINARY_DIR}/adapters/${_config}_${_inst}.cpp)
    add_custom_command(
      OUTPUT ${_out}
      COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/rtl_instance.cpp.in -DOUT=${_out}
              -DVC=${STEREOVP_VERILATED_PARAMS} -DPREFIX=${STEREOVP_VERILATED_PREFIX} -DTYPE=${_type}
              -DCONFIG=${_config} -DINSTANCE=${_inst} -DSTREAMS=${_streams}
              -P ${PROJECT_SOURCE_DIR}/cmake/rtl_adapter.cmake
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rtl_instance.cpp.in ${PROJECT_SOURCE_DIR}/cmake/rtl_adapter.cmake
              ${CMAKE_BINARY_DIR}/gen/${_config}/include/soc.h
      COMMENT "RTL adapter of ${_inst} (${_config})"
      VERBATIM)
    list(APPEND _adapters ${_out})
    list(APPEND _models ${STEREOVP_VERILATED_TARGET})
  endforeach()
endforeach()

stereovp_add_component(rtl SOURCES rtl_block.cpp rtl_model_registry.cpp rtl_component.cpp ${_adapters}
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_common stereovp_stream ${_models})
# stereovp_accel (the specs, stream_block_report) comes with the platform, which links it whole.
set(STEREOVP_RTL_MODELS ON PARENT_SCOPE)
