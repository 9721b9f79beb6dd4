add_library(pv_render STATIC scene_renderer.cpp scene_mesh_totals.cpp project_vertices.cpp project_exports.cpp singh_setup.cpp cpu_projection.cpp painted_weights.cpp widget_setup.cpp panorama_setup.cpp scene_structure.cpp scene_camera.cpp scene_projection.cpp destination_frames.cpp)
target_link_libraries(pv_render PUBLIC pv_scene pv_mesh pv_gpu pv_image pv_camera PRIVATE polyview_warnings Threads::Threads)
# The CPU twin's batch loops vectorise only when sqrt need not set errno and a compare or divide
# may be evaluated unconditionally; neither option changes a result (no reassociation, no FMA).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(cpu_projection.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif()
