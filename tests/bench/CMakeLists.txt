add_executable(bench_render bench_render.cpp bench_project.cpp)
target_link_libraries(bench_render PRIVATE pv_render benchmark::benchmark polyview_warnings)
target_sources(bench_render PRIVATE bench_layout.cpp)
target_sources(bench_render PRIVATE bench_panorama.cpp)
