# cmake -DBUILD=<host build dir> -DWORK=<scratch dir> -DSTEREOVP=<stereovp binary>
#       -DSOURCE=<repository> -P sdk_out_of_tree.cmake
#
# Installs the SDK from BUILD into WORK/prefix, copies the SDK's example app
# to WORK/app (outside the tree), builds it with find_package(stereovp-sdk)
# and with the plain Makefile, and runs both ELFs on the VP: the app prints
# 4 lines and exits with 4; neither run may warn about a config mismatch.
foreach(_var BUILD WORK STEREOVP SOURCE)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "${_var} not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK}")
set(_sdk "${WORK}/prefix/share/stereovp-sdk")
run(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix")
foreach(_f stereovp.mk cmake/stereovp-sdkConfig.cmake bsp/stereovp.ld gen/zu9eg/include/soc.h example/main.c)
  if(NOT EXISTS "${_sdk}/${_f}")
    message(FATAL_ERROR "the SDK lacks ${_f}")
  endif()
endforeach()
file(COPY "${_sdk}/example/" DESTINATION "${WORK}/app")

run(${CMAKE_COMMAND} -S "${WORK}/app" -B "${WORK}/app-build" -G Ninja
    "-DCMAKE_TOOLCHAIN_FILE=${_sdk}/cmake/aarch64-toolchain.cmake" "-DCMAKE_PREFIX_PATH=${WORK}/prefix")
run(${CMAKE_COMMAND} --build "${WORK}/app-build")
find_program(MAKE make REQUIRED)
run(${MAKE} -C "${WORK}/app" "STEREOVP_SDK=${_sdk}")

foreach(_elf "${WORK}/app-build/apps/sdk_example.elf" "${WORK}/app/sdk_example.elf")
  execute_process(COMMAND "${STEREOVP}" run "${SOURCE}/configs/zu9eg.yaml" --firmware "${_elf}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 4)
    message(FATAL_ERROR "${_elf}: exit status ${rc}, expected 4 (lines printed)\n${out}\n${err}")
  endif()
  if(NOT out MATCHES "sdk_example on zu9eg: UART0 at 0xff000000\n" OR NOT out MATCHES "tick 3 at [0-9]+ us")
    message(FATAL_ERROR "${_elf}: unexpected output\n${out}")
  endif()
  if(err MATCHES "was built for SoC config")
    message(FATAL_ERROR "${_elf}: config mismatch warning for its own config\n${err}")
  endif()
endforeach()
message(STATUS "SDK example built with CMake and make, both ran: exit 4")
