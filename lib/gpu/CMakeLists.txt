add_library(pv_gpu STATIC context.cpp egl_context.cpp osmesa_context.cpp gl_api.cpp program.cpp
                          render_target.cpp mesh_renderer.cpp)
target_link_libraries(pv_gpu PUBLIC pv_core pv_camera pv_mesh pv_shaders
                      PRIVATE PkgConfig::EGL PkgConfig::OSMESA polyview_warnings)
# glcorearb.h only: GL functions come from the context's proc-address loader, never from libGL.
target_include_directories(pv_gpu PUBLIC ${GLCOREARB_INCLUDE_DIR})
