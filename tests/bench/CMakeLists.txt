add_executable(bench_render bench_render.cpp bench_project.cpp)
target_link_libraries(bench_render PRIVATE pv_render benchmark::benchmark polyview_warnings)
target_sources(bench_render PRIVATE bench_layout.cpp)
target_sources(bench_render PRIVATE bench_panorama.cpp)

# Disparity on Middlebury's Aloe pair against StereoSGBM (scripts/benchmark-disparity.sh).
add_executable(bench_disparity bench_disparity.cpp)
target_link_libraries(bench_disparity PRIVATE pv_eval opencv_core opencv_imgcodecs polyview_warnings)
target_include_directories(bench_disparity PRIVATE ${OpenCV_INCLUDE_DIRS})

# t-DBVM novel views against the renderer's ground truth, and their speed (scripts/benchmark-tdbvm.sh).
add_executable(bench_tdbvm bench_tdbvm.cpp)
target_link_libraries(bench_tdbvm PRIVATE pv_ibr_capture pv_eval polyview_warnings)

# The t-DBVM morph at 640x480 from a prepared triangle in memory (true depths from the renderer).
add_executable(bench_morph bench_morph.cpp)
target_link_libraries(bench_morph PRIVATE pv_ibr_capture pv_eval benchmark::benchmark polyview_warnings)

# Augmented-panorama frames at 1920x1080 on interior.exr (scripts/benchmark-augment.sh).
add_executable(bench_augment bench_augment.cpp)
target_link_libraries(bench_augment PRIVATE pv_augment pv_ibr_capture benchmark::benchmark polyview_warnings)
