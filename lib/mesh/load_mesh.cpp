// load_mesh_file: checks the path, undoes a .gz suffix and hands the bytes to the loader for the extension.

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/input_file.h"
#include "mesh/mesh_loaders.h"

namespace pv {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

Mesh load_mesh_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  require_regular_file(path, "a mesh file");  // a directory or a FIFO would fail obscurely or block
  std::string ext = lower(path.extension().string());
  const bool gzipped = ext == ".gz";
  if (gzipped) ext = lower(path.stem().extension().string());  // dragon.ply.gz -> .ply

  const bool gltf = ext == ".gltf" || ext == ".glb";
  const bool ply = ext == ".ply";
  const bool assimp = ext == ".obj" || ext == ".off" || ext == ".stl";
  if (!gltf && !ply && !assimp)
    throw InputError(file, "",
                     "cannot read mesh: unknown extension '" + ext +
                         "' (expected .gltf .glb .ply .obj .off .stl, optionally + .gz)");

  std::vector<unsigned char> bytes = mesh_detail::read_file_bytes(path, file);
  if (gzipped) bytes = mesh_detail::gunzip_bytes(bytes, file);
  if (bytes.empty()) throw InputError(file, "byte 0", "cannot read mesh: file is empty; expected a mesh");
  if (gltf) return mesh_detail::load_gltf_bytes(bytes, ext == ".glb", path.parent_path(), file);
  if (ply) return mesh_detail::load_ply_bytes(bytes, file);
  return mesh_detail::load_assimp_bytes(bytes, ext.substr(1), file);
}

}  // namespace pv
