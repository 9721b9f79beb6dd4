include(GoogleTest)

# GoogleTest's main, ended without library teardown (test_main.cpp); compiled once for every program.
add_library(pv_test_main STATIC test_main.cpp)
target_link_libraries(pv_test_main PUBLIC pv_core GTest::gtest PRIVATE polyview_warnings)

# One test program per module; test data is fetched by the fixture in tests/golden (POLYVIEW_DATA).
function(pv_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} pv_test_main polyview_warnings)
  target_compile_definitions(${name} PRIVATE POLYVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED test_data
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endfunction()

pv_unit_test(test_mesh SOURCES test_mesh_load.cpp test_mesh_procedural.cpp test_mesh_weld.cpp LIBS pv_mesh)
pv_unit_test(test_camera SOURCES test_camera.cpp LIBS pv_camera)
pv_unit_test(test_scene SOURCES test_scene.cpp test_scene_augmented.cpp LIBS pv_scene)
pv_unit_test(test_gpu SOURCES test_gpu.cpp LIBS pv_gpu)
pv_unit_test(test_cli SOURCES test_cli.cpp LIBS pv_mesh)
target_compile_definitions(test_cli PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_cli polyview)
pv_unit_test(test_schema SOURCES test_schema.cpp LIBS pv_scene)
pv_unit_test(test_singh SOURCES test_singh.cpp LIBS pv_camera)
pv_unit_test(test_singh_rotation SOURCES test_singh_rotation.cpp LIBS pv_render)
pv_unit_test(test_singh_gpu SOURCES test_singh_gpu.cpp LIBS pv_render)
pv_unit_test(test_singh_depth SOURCES test_singh_depth.cpp LIBS pv_render)
pv_unit_test(test_mesh_subdivide SOURCES test_mesh_subdivide.cpp test_mesh_subdivide_adaptive.cpp LIBS pv_mesh)
pv_unit_test(test_singh_painted SOURCES test_singh_painted.cpp LIBS pv_render)
pv_unit_test(test_cpu_projection SOURCES test_cpu_projection.cpp LIBS pv_render)
pv_unit_test(test_mesh_scalars SOURCES test_mesh_scalars.cpp test_weights_file.cpp LIBS pv_mesh ZLIB::ZLIB)
pv_unit_test(test_scene_meshes SOURCES test_scene_meshes.cpp LIBS pv_render)
pv_unit_test(test_widgets SOURCES test_widgets.cpp LIBS pv_camera)
pv_unit_test(test_widget_layout SOURCES test_widget_layout.cpp LIBS pv_camera nlohmann_json::nlohmann_json)
pv_unit_test(test_widget_layout_shell SOURCES test_widget_layout_shell.cpp LIBS pv_camera nlohmann_json::nlohmann_json)
pv_unit_test(test_widgets_gpu SOURCES test_widgets_gpu.cpp test_destination_frames.cpp test_widget_lighting.cpp LIBS pv_render)
pv_unit_test(test_ray_caster SOURCES test_ray_caster.cpp LIBS pv_mesh)
pv_unit_test(test_keyframe_panorama SOURCES test_keyframe_panorama.cpp LIBS pv_camera)
pv_unit_test(test_panorama_gpu SOURCES test_panorama_gpu.cpp LIBS pv_render)
pv_unit_test(test_report SOURCES test_report.cpp LIBS pv_report pv_contact_sheet)
pv_unit_test(test_compare SOURCES test_image_metrics.cpp test_compare_cli.cpp
             LIBS pv_image_metrics nlohmann_json::nlohmann_json)
target_compile_definitions(test_compare PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_compare polyview)
# compare --ssim against scikit-image's structural_similarity, live: Debian's python3-skimage, so
# /usr/bin/python3, not whichever python3 comes first on PATH; skipped (exit 77) without it.
add_test(NAME compare_ssim_matches_skimage
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_ssim_skimage.py $<TARGET_FILE:polyview>)
set_tests_properties(compare_ssim_matches_skimage PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
pv_unit_test(test_batch SOURCES test_batch.cpp LIBS pv_batch)
pv_unit_test(test_resource_limits SOURCES test_resource_limits.cpp LIBS pv_batch)
pv_unit_test(test_process_exit SOURCES test_process_exit.cpp LIBS pv_image)
pv_unit_test(test_animation SOURCES test_animation.cpp LIBS pv_scene)
pv_unit_test(test_batch_cli SOURCES test_batch_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_batch_cli PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_batch_cli polyview)
pv_unit_test(test_ibr SOURCES test_ibr_object_movie.cpp test_ibr_triangulation.cpp test_ibr_rectification.cpp
             test_ibr_disparity.cpp test_ibr_triangle_depth.cpp
             test_ibr_direction_path.cpp LIBS pv_ibr pv_eval opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(test_ibr PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")  # cli_harness.h (its folders only)
pv_unit_test(test_ibr_capture SOURCES test_ibr_capture.cpp test_ibr_prepare.cpp LIBS pv_ibr_capture opencv_core opencv_imgproc)
target_compile_definitions(test_ibr_capture PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_ibr_capture polyview)
pv_unit_test(test_ibr_morph SOURCES test_ibr_morph.cpp LIBS pv_ibr_capture pv_eval)
pv_unit_test(test_pano SOURCES test_srf.cpp test_pano_view.cpp test_pano_gpu.cpp test_close_up.cpp
             LIBS pv_pano)
pv_unit_test(test_augment SOURCES test_augment.cpp LIBS pv_augment)
pv_unit_test(test_pano_cli SOURCES test_pano_cli.cpp LIBS pv_pano nlohmann_json::nlohmann_json)
target_compile_definitions(test_pano_cli PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_pano_cli polyview)
pv_unit_test(test_quick_look SOURCES test_quick_look.cpp LIBS pv_scene pv_image nlohmann_json::nlohmann_json)
target_compile_definitions(test_quick_look PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_quick_look polyview)
# Paths and messages: temporaries, input kinds, control characters, one-line diagnostics.
pv_unit_test(test_paths SOURCES test_core_files.cpp test_scene_paths.cpp LIBS pv_batch)
# The fuzzers' crashing inputs (tests/fuzz/crashers/) through the harnesses' entry points, in
# the normal build (no libFuzzer: PV_FUZZ_NO_MAIN leaves their main out).
set(fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
pv_unit_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp ${fuzz_dir}/fuzz_input_file.cpp
             ${fuzz_dir}/fuzz_scene.cpp ${fuzz_dir}/fuzz_scene_source.cpp ${fuzz_dir}/fuzz_override.cpp
             ${fuzz_dir}/fuzz_mesh.cpp ${fuzz_dir}/fuzz_object_movie.cpp ${fuzz_dir}/fuzz_image.cpp
             ${fuzz_dir}/fuzz_frame_list.cpp
             LIBS pv_scene pv_mesh pv_ibr pv_image pv_batch)
target_compile_definitions(test_fuzz_regressions PRIVATE PV_FUZZ_NO_MAIN)
target_include_directories(test_fuzz_regressions PRIVATE ${fuzz_dir})
pv_unit_test(test_cli_contract SOURCES test_cli_contract.cpp)
target_compile_definitions(test_cli_contract PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
target_link_libraries(test_cli_contract PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_cli_contract polyview)
pv_unit_test(test_memory_bounds SOURCES test_memory_bounds.cpp LIBS pv_render pv_pano ZLIB::ZLIB)
target_compile_definitions(test_memory_bounds PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_memory_bounds polyview)
pv_unit_test(test_required_data SOURCES test_required_data.cpp)
