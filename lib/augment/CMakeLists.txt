# Augmented panoramas (the augmented-panoramas paper): object movies placed on SRFs, their object
# and shadow layers as homographies of OM views, compositing, and the frame renderer for scenes.
add_library(pv_augment STATIC placed_object.cpp om_view_source.cpp layer_homography.cpp layer_warp.cpp
                              augmented_renderer.cpp)
target_link_libraries(pv_augment PUBLIC pv_pano pv_ibr pv_render PRIVATE opencv_core opencv_imgproc polyview_warnings)
target_include_directories(pv_augment PRIVATE ${OpenCV_INCLUDE_DIRS})
