# The image-based path of the augmented-panoramas paper: object movies, the spherical
# triangulation of their views, rectification, disparity and the t-DBVM morph. pv_ibr needs no GL;
# rendering an object movie's views with the renderer (capture, truth) is pv_ibr_capture; measuring
# the results against ground truth is lib/eval.
add_library(pv_ibr STATIC load_object_movie.cpp write_manifest.cpp view_geometry.cpp captured_range.cpp
                          view_triangulation.cpp rectification.cpp capture_plan.cpp disparity.cpp
                          triangle_depth.cpp triangle_anchors.cpp prepare_cache.cpp direction_path.cpp
                          morph.cpp novel_view_warp.cpp view_mesh_warp.cpp novel_views.cpp)
target_link_libraries(pv_ibr PUBLIC pv_core pv_image pv_scene glm::glm nlohmann_json::nlohmann_json
                      PRIVATE Qhull::qhull_r opencv_core opencv_imgproc opencv_calib3d opencv_ximgproc polyview_warnings)
target_include_directories(pv_ibr PRIVATE ${OpenCV_INCLUDE_DIRS})

add_library(pv_ibr_capture STATIC capture_object_movie.cpp view_renderer.cpp)
target_link_libraries(pv_ibr_capture PUBLIC pv_ibr pv_render PRIVATE polyview_warnings)
