# Embeds the GLSL sources into the binary at build time (never loaded by path at run time).
set(shader_entries
  projection_glsl=${CMAKE_CURRENT_SOURCE_DIR}/projection.glsl
  frame_interface_glsl=${CMAKE_CURRENT_SOURCE_DIR}/frame_interface.glsl
  singh_glsl=${CMAKE_CURRENT_SOURCE_DIR}/singh.glsl
  widgets_glsl=${CMAKE_CURRENT_SOURCE_DIR}/widgets.glsl
  mesh_vert=${CMAKE_CURRENT_SOURCE_DIR}/mesh.vert
  mesh_frag=${CMAKE_CURRENT_SOURCE_DIR}/mesh.frag
  singh_vertices_comp=${CMAKE_CURRENT_SOURCE_DIR}/singh_vertices.comp
  pano_mapping_glsl=${CMAKE_CURRENT_SOURCE_DIR}/pano_mapping.glsl
  dewarp_vert=${CMAKE_CURRENT_SOURCE_DIR}/dewarp.vert
  dewarp_frag=${CMAKE_CURRENT_SOURCE_DIR}/dewarp.frag)
set(shader_files)
foreach(entry IN LISTS shader_entries)
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND shader_files "${path}")
endforeach()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" shader_arg "${shader_entries}")  # a list survives the shell as name=path|name=path
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} "-DSHADERS=${shader_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
add_library(pv_shaders STATIC ${generated})
target_include_directories(pv_shaders PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# The C++ twin (lib/camera/projection.h) #includes projection.glsl and the other shared headers directly.
target_include_directories(pv_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
