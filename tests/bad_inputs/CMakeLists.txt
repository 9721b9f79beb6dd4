# The bad-input suite (cases.txt): each input exits 2 with "FILE: PLACE", quickly, writing nothing.
# Its binary and large inputs are made in the build folder by make_bad_inputs.sh.
add_test(NAME bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.sh $<TARGET_FILE:polyview>
                                 ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(bad_inputs PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 900
                     ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
