# Output safety (run_output_safety.sh): names stay in the output folder, files are replaced
# atomically, a read-only folder or a full disk fails cleanly (these two skip without mount), no
# link leads a scene's output or a temporary elsewhere, read-only object movies cache per user.
foreach(part escape atomic read_only full_disk symlink planted_temporary read_only_cache)
  add_test(NAME output_safety_${part}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_output_safety.sh $<TARGET_FILE:polyview>
                   ${PROJECT_SOURCE_DIR}/tests/bad_inputs/scenes/good.json ${CMAKE_CURRENT_BINARY_DIR}/${part} ${part})
  set_tests_properties(output_safety_${part} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
