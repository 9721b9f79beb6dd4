add_library(pv_core STATIC error.cpp malloc_tuning.cpp progress.cpp)
target_include_directories(pv_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(pv_core PUBLIC glm::glm PRIVATE polyview_warnings nlohmann_json::nlohmann_json)
