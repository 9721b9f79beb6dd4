// Harness: a mesh file through load_mesh_file. The first byte picks the extension (and so the
// reader: PLY ASCII or binary from its header, OBJ/OFF/STL through Assimp, glTF, GLB, gzip of
// one of those, the second byte picking the inner one); the rest is the file.

#include "core/error.h"
#include "fuzz_entry.h"
#include "mesh/mesh.h"

namespace pv::fuzz {

namespace {
constexpr const char* kExtensions[] = {".ply", ".obj", ".off", ".stl", ".gltf", ".glb", ".gz"};
constexpr std::size_t kPlain = 6;  // the first six: kExtensions without .gz
}  // namespace

void feed_mesh(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  const std::string ext = kExtensions[data[0] % 7];
  const std::string name = ext == ".gz" ? std::string("mesh") + kExtensions[data[1] % kPlain] + ".gz" : "mesh" + ext;
  const auto path = write_input_file(name, data + 2, size - 2);
  try {
    load_mesh_file(path);
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_mesh)
