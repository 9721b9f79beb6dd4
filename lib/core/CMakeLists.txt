find_package(OpenSSL REQUIRED)  # sha256 of files (core/file_hash.h)
add_library(pv_core STATIC atomic_file.cpp error.cpp file_name.cpp input_file.cpp file_hash.cpp malloc_tuning.cpp progress.cpp event_log.cpp resource_limits.cpp json_depth.cpp process_exit.cpp nearest_name.cpp pan_tilt.cpp)
target_include_directories(pv_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(pv_core PUBLIC glm::glm PRIVATE polyview_warnings nlohmann_json::nlohmann_json OpenSSL::Crypto)
