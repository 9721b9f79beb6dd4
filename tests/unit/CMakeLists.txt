include(GoogleTest)

# One test program per module; test data is fetched by the fixture in tests/golden (POLYVIEW_DATA).
function(pv_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main polyview_warnings)
  target_compile_definitions(${name} PRIVATE POLYVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED test_data
                       ENVIRONMENT "POLYVIEW_DATA=${POLYVIEW_DATA_DIR}")
endfunction()

pv_unit_test(test_mesh SOURCES test_mesh_load.cpp test_mesh_procedural.cpp LIBS pv_mesh)
pv_unit_test(test_camera SOURCES test_camera.cpp LIBS pv_camera)
pv_unit_test(test_scene SOURCES test_scene.cpp LIBS pv_scene)
pv_unit_test(test_gpu SOURCES test_gpu.cpp LIBS pv_gpu)
pv_unit_test(test_cli SOURCES test_cli.cpp LIBS pv_mesh)
target_compile_definitions(test_cli PRIVATE POLYVIEW_BINARY="$<TARGET_FILE:polyview>")
add_dependencies(test_cli polyview)
pv_unit_test(test_schema SOURCES test_schema.cpp LIBS pv_scene)
pv_unit_test(test_singh SOURCES test_singh.cpp LIBS pv_camera)
pv_unit_test(test_singh_gpu SOURCES test_singh_gpu.cpp LIBS pv_render)
pv_unit_test(test_singh_depth SOURCES test_singh_depth.cpp LIBS pv_render)
pv_unit_test(test_mesh_subdivide SOURCES test_mesh_subdivide.cpp LIBS pv_mesh)
