# A real single-node Slurm cluster (scripts/slurm/local-cluster.sh) renders a 100-frame scene as an
# array job with an injected failure; verify's resubmission list is resubmitted and the frames are
# compared byte for byte with a single-process render. Skipped (exit 77) without Slurm or root.
add_test(NAME slurm_array
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_array.sh $<TARGET_FILE:polyview>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_array)
set_tests_properties(slurm_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)
