add_library(pv_camera STATIC camera.cpp singh.cpp widget_cameras.cpp)
target_link_libraries(pv_camera PUBLIC pv_core pv_shaders glm::glm PRIVATE polyview_warnings)
target_sources(pv_camera PRIVATE widget_layout.cpp)
