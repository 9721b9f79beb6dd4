add_library(pv_render STATIC scene_renderer.cpp project_vertices.cpp project_exports.cpp singh_setup.cpp)
target_link_libraries(pv_render PUBLIC pv_scene pv_mesh pv_gpu pv_image pv_camera PRIVATE polyview_warnings)
