# Golden image tests (OIIO testsuite layout): each folder holds scene.json, a reference image and
# the tolerance its comparison uses. Third-party data is fetched once by the test_data fixture.
add_test(NAME fetch_test_data COMMAND ${PROJECT_SOURCE_DIR}/scripts/fetch-data.sh ${POLYVIEW_DATA_DIR})
set_tests_properties(fetch_test_data PROPERTIES FIXTURES_SETUP test_data TIMEOUT 900)

file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(case_dir IN LISTS golden_cases)
  if(NOT EXISTS ${case_dir}/scene.json)
    continue()
  endif()
  get_filename_component(case ${case_dir} NAME)
  add_test(NAME golden_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:polyview> ${case_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/${case})
  set_tests_properties(golden_${case} PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 300
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endforeach()

# EGL and OSMesa must draw the same image (within the stated tolerance) for the same scene.
foreach(case bunny helix)
  add_test(NAME backends_agree_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_backends_agree.sh $<TARGET_FILE:polyview>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${case} ${CMAKE_CURRENT_BINARY_DIR}/backends_${case})
  set_tests_properties(backends_agree_${case} PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 300
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endforeach()

# Known answers that are pairs of scenes drawing the same picture (no stored reference needed).
foreach(case singh_fig4_known_answer)
  add_test(NAME known_answer_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scenes_agree.sh $<TARGET_FILE:polyview>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${case} ${CMAKE_CURRENT_BINARY_DIR}/${case})
  set_tests_properties(known_answer_${case} PROPERTIES TIMEOUT 300)
endforeach()
