# cmake -DBUILD=<build dir> -DPREFIX=<empty prefix> -DSOURCE=<source dir> -DELF=<hello.elf>
#       -P install_test.cmake
#
# Installs the build into PREFIX and runs the installed stereovp from another
# directory on a copy of configs/zu9eg.yaml: the validator, the catalog and the
# image module must all be found relative to the installed executable.
foreach(_var BUILD PREFIX SOURCE ELF)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "${_var} not set")
  endif()
endforeach()

file(REMOVE_RECURSE "${PREFIX}")
set(_work "${PREFIX}-work")
file(REMOVE_RECURSE "${_work}")
file(MAKE_DIRECTORY "${_work}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${_err}")
endif()
foreach(_f bin/stereovp lib/stereovp/stereovp_opencv.so share/stereovp/python/gen/config/__init__.py
           share/stereovp/python/gen/blocks/axi_dma.yaml share/stereovp/configs/zu9eg.yaml)
  if(NOT EXISTS "${PREFIX}/${_f}")
    message(FATAL_ERROR "not installed: ${_f}")
  endif()
endforeach()
file(COPY "${SOURCE}/configs/zu9eg.yaml" DESTINATION "${_work}")

# A fresh cache, so the installed validator really runs.
function(run_installed out_var err_var rc_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=STEREOVP_HOME "XDG_CACHE_HOME=${_work}/cache"
                          "${PREFIX}/bin/stereovp" ${ARGN}
                  WORKING_DIRECTORY "${_work}" OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _rc)
  set(${out_var} "${_out}" PARENT_SCOPE)
  set(${err_var} "${_err}" PARENT_SCOPE)
  set(${rc_var} "${_rc}" PARENT_SCOPE)
endfunction()

run_installed(_out _err _rc run zu9eg.yaml --firmware "${ELF}")
if(NOT _rc EQUAL 0 OR NOT _out MATCHES "Hello from stereovp on zu9eg")
  message(FATAL_ERROR "installed stereovp run failed (${_rc}):\n${_out}\n${_err}")
endif()

# A config error still names the file as the user gave it.
file(WRITE "${_work}/bad.yaml" "platform: {name: bad}\ncpu: {frequency: fast}\ncomponents: {}\n")
run_installed(_out _err _rc run bad.yaml --firmware "${ELF}")
if(NOT _rc EQUAL 2 OR NOT _err MATCHES "^bad.yaml:2:18: error: cpu.frequency: expected a frequency")
  message(FATAL_ERROR "installed stereovp: bad config gave (${_rc}):\n${_err}")
endif()

# eval's message comes from the image module, so this proves the installed module loads.
run_installed(_out _err _rc eval --disparity missing.png --gt missing.png)
if(NOT _rc EQUAL 2 OR NOT _err MATCHES "eval: error: --disparity: cannot read image 'missing.png'")
  message(FATAL_ERROR "installed stereovp eval (${_rc}):\n${_err}")
endif()

run_installed(_out _err _rc --version)
if(NOT _rc EQUAL 0 OR NOT _out MATCHES "block catalog [0-9a-f]+")
  message(FATAL_ERROR "installed stereovp --version (${_rc}):\n${_out}${_err}")
endif()
# A binary moved away from its lib/ and share/ says what is missing instead of failing obscurely.
file(MAKE_DIRECTORY "${_work}/alone/bin")
file(COPY "${PREFIX}/bin/stereovp" DESTINATION "${_work}/alone/bin")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=STEREOVP_HOME "XDG_CACHE_HOME=${_work}/cache-alone"
                        "${_work}/alone/bin/stereovp" run zu9eg.yaml --firmware "${ELF}"
                WORKING_DIRECTORY "${_work}" ERROR_VARIABLE _err RESULT_VARIABLE _rc OUTPUT_QUIET)
if(NOT _rc EQUAL 1 OR NOT _err MATCHES "stereovp: the config validator is missing: no ${_work}/alone/share/stereovp/python/gen/config")
  message(FATAL_ERROR "a stereovp without its validator (${_rc}):\n${_err}")
endif()
execute_process(COMMAND "${_work}/alone/bin/stereovp" eval --disparity a.png --gt b.png
                WORKING_DIRECTORY "${_work}" ERROR_VARIABLE _err RESULT_VARIABLE _rc OUTPUT_QUIET)
if(NOT _rc EQUAL 1 OR NOT _err MATCHES "stereovp: cannot load the image module ${_work}/alone/lib/stereovp/stereovp_opencv.so")
  message(FATAL_ERROR "a stereovp without its image module (${_rc}):\n${_err}")
endif()
message(STATUS "installed into ${PREFIX}, ran from ${_work}")
