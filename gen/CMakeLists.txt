# Generated sources from the block catalog (gen/blocks) and SoC configs.
#
#   STEREOVP_GEN_CXX_DIR          include dir of the generated C++ register headers
#   stereovp_gen_cxx              target that (re)generates them
#   stereovp_generate_soc(NAME)   target stereovp_gen_<NAME>: ${CMAKE_BINARY_DIR}/gen/<NAME>/
#                                 (include/soc.h, include/soc_memory.ld, rtl/, docs/)
#                                 from configs/<NAME>.yaml; sets STEREOVP_GEN_<NAME>_DIR.

set(_gen_src ${PROJECT_SOURCE_DIR}/gen)

# The generator needs PyYAML and Jinja2.  A pyenv/venv interpreter found first
# on PATH may lack them while Debian's has them (python3-yaml, python3-jinja2),
# so fall back to /usr/bin/python3 rather than fail half-way through a build.
set(STEREOVP_GEN_PYTHON ${Python3_EXECUTABLE})
execute_process(COMMAND ${STEREOVP_GEN_PYTHON} -c "import yaml, jinja2"
                RESULT_VARIABLE _gen_py_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT _gen_py_ok EQUAL 0 AND EXISTS /usr/bin/python3)
  set(STEREOVP_GEN_PYTHON /usr/bin/python3)
  execute_process(COMMAND ${STEREOVP_GEN_PYTHON} -c "import yaml, jinja2"
                  RESULT_VARIABLE _gen_py_ok OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT _gen_py_ok EQUAL 0)
  message(FATAL_ERROR "gen/: no Python 3 with PyYAML and Jinja2 (apt-get install python3-yaml python3-jinja2)")
endif()
set(STEREOVP_GEN_PYTHON ${STEREOVP_GEN_PYTHON} CACHE INTERNAL "Python running the generator")
# The block catalog: one file per type, discovered, so adding a type touches no
# list here. STEREOVP_CATALOG_TYPES names them for the folders whose sources
# follow the type names (models/accel/<type>.cpp, ...; cmake/stereovp.cmake).
file(GLOB _catalog_files CONFIGURE_DEPENDS ${_gen_src}/blocks/*.yaml)
list(SORT _catalog_files)
set(_catalog_types)
foreach(_file IN LISTS _catalog_files)
  get_filename_component(_type ${_file} NAME_WE)
  list(APPEND _catalog_types ${_type})
endforeach()
set(STEREOVP_CATALOG_TYPES ${_catalog_types} CACHE INTERNAL "block catalog types (gen/blocks/*.yaml)")

# Every file of the package (the generator's code, schemas, templates, the
# test-bench library, the event readers, the sweep tools), discovered, so a new
# or removed file needs no edit here. The list itself is a dependency: a file
# that disappears leaves every remaining input older than the outputs, and
# only the list's change re-runs the generator and re-copies the package.
file(GLOB_RECURSE _gen_files CONFIGURE_DEPENDS ${_gen_src}/*)
list(FILTER _gen_files EXCLUDE REGEX "/__pycache__/|\\.pyc$|/CMakeLists\\.txt$")
list(SORT _gen_files)
set(_gen_manifest ${CMAKE_BINARY_DIR}/gen/package_files.txt)
string(REPLACE ";" "\n" _gen_manifest_text "${_gen_files}")
file(CONFIGURE OUTPUT ${_gen_manifest} CONTENT "${_gen_manifest_text}\n" @ONLY)
set(STEREOVP_GEN_PACKAGE_FILES ${_gen_files} ${_gen_manifest} CACHE INTERNAL "every file of the gen package and their list")
# The generator's inputs: the package without `stereovp sweep` / `plot` (gen/sweep).
set(_generator_files ${_gen_files})
list(FILTER _generator_files INCLUDE REGEX "\\.(py|yaml|j2)$")
list(FILTER _generator_files EXCLUDE REGEX "/sweep/")
set(STEREOVP_GEN_DEPENDS ${_generator_files} ${_gen_manifest} CACHE INTERNAL "inputs of the stereovp generator")

# The C++ headers of every catalog type: stereovp/regs/<window>.h (registers)
# and stereovp/model/<type>.h (parameters, ports, latency, resources), and
# stereovp/catalog_hash.h. Headers whose bytes did not change keep their
# timestamps. They are generated once here to learn their names: as byproducts
# of the build step, ninja waits for them before compiling their users, which
# otherwise compile against the previous headers on the first build after a
# gen/ edit (a header an object depends on only through its depfile is not
# known to be an output).
set(_cxx_dir ${CMAKE_BINARY_DIR}/gen/cxx)
set(_cxx_stamp ${CMAKE_BINARY_DIR}/gen/cxx.stamp)
execute_process(COMMAND ${STEREOVP_GEN_PYTHON} -m gen --cxx-regs ${_cxx_dir}
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _cxx_ok ERROR_VARIABLE _cxx_err)
if(NOT _cxx_ok EQUAL 0)
  message(WARNING "gen/: the C++ headers could not be generated (the build will say why):\n${_cxx_err}")
endif()
file(GLOB_RECURSE _cxx_headers ${_cxx_dir}/stereovp/*.h)
add_custom_command(
  OUTPUT ${_cxx_stamp}
  BYPRODUCTS ${_cxx_headers}
  COMMAND ${STEREOVP_GEN_PYTHON} -m gen --cxx-regs ${_cxx_dir}
  COMMAND ${CMAKE_COMMAND} -E touch ${_cxx_stamp}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS ${STEREOVP_GEN_DEPENDS}
  COMMENT "Generating C++ register and model headers from gen/blocks"
  VERBATIM)
add_custom_target(stereovp_gen_cxx DEPENDS ${_cxx_stamp})
set(STEREOVP_GEN_CXX_DIR ${_cxx_dir} PARENT_SCOPE)

# stereovp_generate_soc(NAME [CONFIG path]): CONFIG defaults to configs/NAME.yaml.
function(stereovp_generate_soc CONFIG_NAME)
  cmake_parse_arguments(ARG "" "CONFIG" "" ${ARGN})
  set(_config ${PROJECT_SOURCE_DIR}/configs/${CONFIG_NAME}.yaml)
  if(ARG_CONFIG)
    set(_config ${ARG_CONFIG})
  endif()
  set(_out ${CMAKE_BINARY_DIR}/gen/${CONFIG_NAME})
  add_custom_command(
    OUTPUT ${_out}/include/soc.h ${_out}/include/soc_memory.ld
    COMMAND ${STEREOVP_GEN_PYTHON} -m gen ${_config} -o ${_out}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS ${_config} ${STEREOVP_GEN_DEPENDS}
    COMMENT "Generating SoC files for configs/${CONFIG_NAME}.yaml"
    VERBATIM)
  if(NOT TARGET stereovp_gen_${CONFIG_NAME})
    add_custom_target(stereovp_gen_${CONFIG_NAME}
      DEPENDS ${_out}/include/soc.h ${_out}/include/soc_memory.ld)
  endif()
  set(STEREOVP_GEN_${CONFIG_NAME}_DIR ${_out} PARENT_SCOPE)
endfunction()
