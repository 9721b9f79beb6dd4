# Evaluation against ground truth, kept apart from the pipeline it measures: a novel view's
# error and SSIM against the truth, true inverse depths for a prepared triangle, and Middlebury's
# bad-pixel counts of a disparity map. Only the tests and benchmarks link it.
add_library(pv_eval STATIC view_error.cpp view_ssim.cpp true_depth.cpp disparity_errors.cpp)
target_include_directories(pv_eval PUBLIC ${PROJECT_SOURCE_DIR}/lib PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(pv_eval PUBLIC pv_ibr PRIVATE opencv_core opencv_imgproc polyview_warnings)
