add_library(pv_image STATIC image_io.cpp compare.cpp)
target_link_libraries(pv_image PUBLIC pv_core PRIVATE OpenImageIO::OpenImageIO polyview_warnings)
