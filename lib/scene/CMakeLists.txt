add_library(pv_scene STATIC json_fields.cpp data_folder.cpp load_scene.cpp load_singh.cpp load_widgets.cpp load_keyframe_panorama.cpp load_augmented.cpp load_animation.cpp animate.cpp scene_source.cpp scene_hash.cpp
            mesh_quick_look.cpp)
target_link_libraries(pv_scene PUBLIC pv_core pv_camera pv_mesh nlohmann_json::nlohmann_json PRIVATE polyview_warnings)
