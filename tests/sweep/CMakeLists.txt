# `stereovp sweep` and `stereovp plot` (gen/sweep): spec validation, designs,
# the Parquet writer, sweeps of the census pipeline on small frames (local and
# on a Dask LocalCluster on loopback), Pareto fronts.
add_test(NAME sweep_pytest
  COMMAND ${CMAKE_COMMAND} -E env
    STEREOVP_BIN=$<TARGET_FILE:stereovp>
    STEREOVP_FIRMWARE_DIR=${STEREOVP_FIRMWARE_DIR}
    MPLBACKEND=Agg
    ${STEREOVP_GEN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_pytest PROPERTIES LABELS "integration" TIMEOUT 900)
