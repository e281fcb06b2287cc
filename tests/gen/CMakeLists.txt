# The generator's pytest suite (config validation, catalog, generated C/C++,
# hand-off files), and apart from it the RTL tests (verilator/iverilog/yosys
# synthesis, most of the time) and the resource calibration check: ctest entries
# that -j2 runs side by side.
# Registered by tests/CMakeLists.txt. STEREOVP_GEN_PYTHON is
# ${Python3_EXECUTABLE} unless that lacks yaml/jinja2 (see gen/CMakeLists.txt).
add_test(NAME gen_pytest
  COMMAND ${STEREOVP_GEN_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/gen
          --ignore=${PROJECT_SOURCE_DIR}/tests/gen/test_rtl.py
          --ignore=${PROJECT_SOURCE_DIR}/tests/gen/test_resources_yosys.py
          --ignore=${PROJECT_SOURCE_DIR}/tests/gen/test_cocotb.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME gen_rtl_pytest
  COMMAND ${STEREOVP_GEN_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/gen/test_rtl.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The generated cocotb benches (Icarus; cocotb and cocotbext-axi from build/pycocotb).
add_test(NAME gen_cocotb_pytest
  COMMAND ${STEREOVP_GEN_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/gen/test_cocotb.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The resource formulas against full synth_xilinx runs (bench/rtl_resources.py --quick).
add_test(NAME gen_resources_pytest
  COMMAND ${STEREOVP_GEN_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/gen/test_resources_yosys.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# FuseSoC (PyPI) lives in build/pydeps, cocotb in build/pycocotb (run.sh);
# test_handoff.py and test_cocotb.py skip without them.
set_tests_properties(gen_pytest gen_rtl_pytest gen_cocotb_pytest gen_resources_pytest PROPERTIES LABELS "gen"
  TIMEOUT 1200
  ENVIRONMENT "STEREOVP_PYDEPS=${PROJECT_BINARY_DIR}/pydeps;STEREOVP_PYCOCOTB=${PROJECT_BINARY_DIR}/pycocotb")
