add_library(pv_mesh STATIC
  load_mesh.cpp
  mesh_file_bytes.cpp
  deflate_size.cpp
  load_gltf.cpp
  gltf_accessors.cpp
  gltf_files.cpp
  load_ply.cpp
  ply_header.cpp
  assimp_single_file_io.cpp
  load_assimp.cpp
  off_check.cpp
  binary_mesh_sizes.cpp
  text_mesh_lines.cpp
  mesh_build.cpp
  mesh_normals.cpp
  weld.cpp
  procedural.cpp
  procedural_tube.cpp
  subdivide.cpp
  subdivide_adaptive.cpp
  edge_midpoint.cpp
  weights_file.cpp
  procedural_mug.cpp)
target_link_libraries(pv_mesh PUBLIC pv_core PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json assimp::assimp ZLIB::ZLIB polyview_warnings)
target_sources(pv_mesh PRIVATE ray_caster.cpp)
target_link_libraries(pv_mesh PRIVATE embree)
