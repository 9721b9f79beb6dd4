# The Python module's pytest suite (Debian's python3-pytest), against the CLI built beside it.
# Without the module (no pybind11-dev) or without pytest/numpy the test is skipped by hand and
# fails under CI=true (tests/skip_or_fail.sh): setup.sh installs all of them.
add_test(NAME python_module
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:polyview>)
set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
