# Golden image tests (OIIO testsuite layout): each folder holds its scene (scene.json, or a `scene`
# file naming one under scenes/), a reference image and the tolerance its comparison uses. Third-
# party data is fetched once by the test_data fixture.
add_test(NAME fetch_test_data COMMAND ${PROJECT_SOURCE_DIR}/scripts/fetch-data.sh ${POLYVIEW_DATA_DIR})
set_tests_properties(fetch_test_data PROPERTIES FIXTURES_SETUP test_data TIMEOUT 900)

# The augmented-panorama scenes' object movies and close-up, made with polyview (needs blender-data).
add_test(NAME make_augmented_data COMMAND ${PROJECT_SOURCE_DIR}/scripts/augmented-data.sh $<TARGET_FILE:polyview>
                                          ${POLYVIEW_DATA_DIR})
set_tests_properties(make_augmented_data PROPERTIES FIXTURES_SETUP augmented_data FIXTURES_REQUIRED test_data
                     TIMEOUT 300)

file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(case_dir IN LISTS golden_cases)
  if(NOT IS_DIRECTORY ${case_dir})
    continue()
  endif()
  get_filename_component(case ${case_dir} NAME)
  add_test(NAME golden_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:polyview> ${case_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/${case})
  set(fixtures test_data)
  if(case MATCHES "^augmented_")
    set(fixtures "test_data;augmented_data")
  endif()
  set_tests_properties(golden_${case} PROPERTIES FIXTURES_REQUIRED "${fixtures}" TIMEOUT 300
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endforeach()

# `polyview check` on the whole folder, in one process: it must read every case as run_golden.sh
# does and render it as `render` does (the augmented cases through their frame), so that the two
# paths cannot drift apart; every case must pass.
add_test(NAME golden_check_all COMMAND $<TARGET_FILE:polyview> check ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(golden_check_all PROPERTIES FIXTURES_REQUIRED "test_data;augmented_data" TIMEOUT 600
                     ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")

# EGL and OSMesa must draw the same image (within the stated tolerance) for the same scene.
foreach(case bunny helix)
  add_test(NAME backends_agree_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_backends_agree.sh $<TARGET_FILE:polyview>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${case} ${CMAKE_CURRENT_BINARY_DIR}/backends_${case})
  set_tests_properties(backends_agree_${case} PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 300
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endforeach()

# Known answers that are pairs of scenes drawing the same picture (no stored reference needed).
foreach(case singh_fig4 singh_blended_facing)
  add_test(NAME known_answer_${case}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/known_answer/run_scenes_agree.sh $<TARGET_FILE:polyview>
                   ${PROJECT_SOURCE_DIR}/tests/known_answer/${case} ${CMAKE_CURRENT_BINARY_DIR}/known_answer_${case})
  set_tests_properties(known_answer_${case} PROPERTIES TIMEOUT 300)
endforeach()

# The layout warns where eq. 4's shell is drawn over the model (frames 1 and 2 of the Fig. 4 orbit).
add_test(NAME shell_warnings_fig4
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_shell_warnings.sh $<TARGET_FILE:polyview> ${PROJECT_SOURCE_DIR}/scenes
                 ${CMAKE_CURRENT_BINARY_DIR}/shell_warnings_fig4 "1 2")
set_tests_properties(shell_warnings_fig4 PROPERTIES TIMEOUT 300)

# Splits a "a|b|c" table row into the variables named after it.
macro(pv_table_row row)
  string(REPLACE "|" ";" _pv_fields "${row}")
  set(_pv_index 0)
  foreach(_pv_name ${ARGN})
    list(GET _pv_fields ${_pv_index} ${_pv_name})
    math(EXPR _pv_index "${_pv_index} + 1")
  endforeach()
endmacro()

# Singh's depth remap (a viewport's z0, z1) changes what occludes what: at one pixel the visible
# surface, told by its mesh's colour (8-bit sRGB as stored in the PNG), must change between two
# scenes that differ only in one camera's depth range.
#   name | scene before | scene after | x | y | colour before | colour after (the pixel's r,g,b)
set(pixel_flips
    "singh_fig9_depth_flip|singh_fig9_head_panorama|singh_fig9_depth_flip|242|206|0.73,0.67,0.61|0.76,0.26,0.22"
    "singh_case2_cube_inside_out|singh_case2_cube|singh_case2_cube_inside_out|240|160|0.88,0.23,0.81|0.56,0.78,0.27")
foreach(flip IN LISTS pixel_flips)
  pv_table_row("${flip}" name before after x y rgb_before rgb_after)
  add_test(NAME pixel_flip_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pixel_flip.sh $<TARGET_FILE:polyview>
                   ${PROJECT_SOURCE_DIR}/scenes/${before}.json ${PROJECT_SOURCE_DIR}/scenes/${after}.json
                   ${x} ${y} ${rgb_before} ${rgb_after} ${CMAKE_CURRENT_BINARY_DIR}/pixel_flip_${name})
  set_tests_properties(pixel_flip_${name} PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 300
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endforeach()

# `polyview check --report`: the HTML report loads in headless Chromium with the failure first and
# every image displayed (skipped, exit 77, when chromium is not installed).
add_test(NAME check_report_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_check_report.sh $<TARGET_FILE:polyview> ${CMAKE_CURRENT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/check_report)
set_tests_properties(check_report_in_browser PROPERTIES FIXTURES_REQUIRED test_data TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")

# Known-answer sequences: frame i of an animated scene against a still scene placed by hand at
# that frame (widgets paper Fig. 4: the default camera orbits in 60-degree steps; the still
# scenes' eyes are rounded to 4 decimals, so a few silhouette pixels may move).
#   name | sequence scene | still scenes' prefix | frames
set(sequences "widgets_fig4_orbit|widgets_fig4_orbit|widgets_fig4_orbit_|4")
foreach(sequence IN LISTS sequences)
  pv_table_row("${sequence}" name scene prefix frames)
  add_test(NAME sequence_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sequence_agrees.sh $<TARGET_FILE:polyview>
                   ${PROJECT_SOURCE_DIR}/scenes/${scene}.json ${PROJECT_SOURCE_DIR}/scenes/${prefix} ${frames}
                   ${CMAKE_CURRENT_BINARY_DIR}/sequence_${name} --fail 0.1 --failpercent 0.1 --warn 0.004 --warnpercent 0.05)
  set_tests_properties(sequence_${name} PROPERTIES TIMEOUT 300)
endforeach()
