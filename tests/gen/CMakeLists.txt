# The generator's pytest suite (config validation, catalog, generated C/C++,
# RTL with verilator/iverilog/yosys).  Registered by tests/CMakeLists.txt.
# STEREOVP_GEN_PYTHON is ${Python3_EXECUTABLE} unless that lacks yaml/jinja2
# (see gen/CMakeLists.txt).
add_test(NAME gen_pytest
  COMMAND ${STEREOVP_GEN_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/gen
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# FuseSoC (PyPI) lives in build/pydeps (run.sh); test_handoff.py skips without it.
set_tests_properties(gen_pytest PROPERTIES LABELS "gen" TIMEOUT 1200
  ENVIRONMENT "STEREOVP_PYDEPS=${PROJECT_BINARY_DIR}/pydeps")
