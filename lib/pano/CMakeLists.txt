# Panoramas of the augmented-panoramas paper: loading (equirectangular, cylindrical), the
# dewarped view's camera, the GPU dewarp and its CPU reference, exposure for 8-bit output, the
# shadow reference frame (SRF) from four clicks with its overlay, and hops to close-up shots.
add_library(pv_pano STATIC load_panorama.cpp pano_mapping.cpp dewarped_view.cpp dewarp_cpu.cpp dewarp_gpu.cpp
                           exposure.cpp srf_clicks.cpp srf.cpp srf_overlay.cpp
                           close_up_homography.cpp close_up_view.cpp hop_view.cpp close_up_composite.cpp)
target_link_libraries(pv_pano PUBLIC pv_core pv_image pv_gpu glm::glm PRIVATE opencv_core opencv_imgproc polyview_warnings)
target_include_directories(pv_pano PRIVATE ${OpenCV_INCLUDE_DIRS})
