# Firmware-driven tests of the stereovp binary (pytest): they run real ELFs
# from the sw/ build on real configs and check outputs, exit statuses and
# reports against values derived from the configs.
add_test(NAME integration_pytest
  COMMAND ${CMAKE_COMMAND} -E env
    STEREOVP_BIN=$<TARGET_FILE:stereovp>
    STEREOVP_FIRMWARE_DIR=${STEREOVP_FIRMWARE_DIR}
    STEREOVP_SANITIZED=$<BOOL:${STEREOVP_SANITIZE}>
    ${STEREOVP_GEN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(integration_pytest PROPERTIES LABELS "integration" TIMEOUT 900)
