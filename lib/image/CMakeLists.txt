# Everything that uses OpenImageIO is a module opened at run time (oiio_module.h says why);
# pv_image is the small static part every program links.
# The perceptual metrics (SSIM, FLIP) are plain C++ on float pixels: a library of their own, which
# the module's compare links and the unit tests test directly.
add_library(pv_image_metrics STATIC ssim.cpp flip.cpp magma.cpp)
target_include_directories(pv_image_metrics PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(pv_image_metrics PUBLIC pv_core PRIVATE polyview_warnings)

add_library(polyview_oiio MODULE image_io.cpp image_read.cpp image_claims.cpp compare.cpp oiio_module_entry.cpp oiio_module_stderr.cpp)
target_include_directories(polyview_oiio PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(polyview_oiio PRIVATE pv_core pv_image_metrics glm::glm OpenImageIO::OpenImageIO polyview_warnings)
# Beside the polyview executable, where the loader looks first; only the entry symbol is exported.
set_target_properties(polyview_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(pv_image STATIC oiio_module_loader.cpp)
target_link_libraries(pv_image PUBLIC pv_core PRIVATE ${CMAKE_DL_LIBS} Threads::Threads polyview_warnings)
target_compile_definitions(pv_image PRIVATE POLYVIEW_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:polyview_oiio>")
add_dependencies(pv_image polyview_oiio)
