// load_mesh_file: checks the path, undoes a .gz suffix and hands the bytes to the loader for the extension.

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/file_name.h"
#include "core/input_file.h"
#include "core/resource_limits.h"
#include "mesh/mesh_loaders.h"

namespace pv {

namespace {

// The format's extension, lower case, a .gz suffix undone: dragon.PLY.gz -> .ply.
std::string inner_extension(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gz" ? lower_extension(path.stem()) : ext;
}

bool known_extension(const std::string& ext) {
  for (const char* known : {".gltf", ".glb", ".ply", ".obj", ".off", ".stl"})
    if (ext == known) return true;
  return false;
}

Mesh load_format(const std::filesystem::path& path, const std::string& file) {
  require_regular_file(path, "a mesh file");  // a directory or a FIFO would fail obscurely or block
  const bool gzipped = lower_extension(path) == ".gz";
  const std::string ext = inner_extension(path);

  const bool gltf = ext == ".gltf" || ext == ".glb";
  const bool ply = ext == ".ply";
  if (!known_extension(ext))
    throw InputError(file, "",
                     "cannot read mesh: unknown extension '" + ext +
                         "'; expected .gltf .glb .ply .obj .off .stl, optionally + .gz");

  std::vector<unsigned char> bytes = mesh_detail::read_file_bytes(path, file);
  if (gzipped) bytes = mesh_detail::gunzip_bytes(bytes, file);
  if (bytes.empty()) throw InputError(file, "byte 0", "cannot read mesh: file is empty; expected a mesh");
  if (gltf) return mesh_detail::load_gltf_bytes(bytes, ext == ".glb", path.parent_path(), file);
  if (ply) return mesh_detail::load_ply_bytes(bytes, file);
  return mesh_detail::load_assimp_bytes(bytes, ext.substr(1), file);
}

Mesh load_checked_mesh_file(const std::filesystem::path& path, const std::string& file, const MeshLoadOptions& options) {
  return share_soup_vertices(load_format(path, file), options.crease_angle);
}

// Every reason says what was expected (the promise of docs/LIMITS.md): a reader's own words where
// it has them, else the format's; a limit's message names the limit instead.
InputError saying_what_was_expected(const InputError& e, const std::string& ext) {
  const std::string& why = e.message();
  if (why.find("expected") != std::string::npos || why.find("the limit ") != std::string::npos) return e;
  std::string format = ext.size() > 1 ? ext.substr(1) : "mesh";
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return std::toupper(c); });
  if (ext == ".gltf") format = "glTF 2.0";
  if (ext == ".glb") format = "GLB (binary glTF 2.0)";
  return InputError(e.file(), e.where(), why + "; expected a well-formed " + format + " file");
}

}  // namespace

bool is_mesh_file_name(const std::filesystem::path& path) { return known_extension(inner_extension(path)); }

Mesh load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string file = path.string();
  try {
    return reading_within_memory(file, "the mesh", [&] { return load_checked_mesh_file(path, file, options); });
  } catch (const InputError& e) {
    throw saying_what_was_expected(e, inner_extension(path));
  }
}

}  // namespace pv
