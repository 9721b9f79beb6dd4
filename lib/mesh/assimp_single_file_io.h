// polyview mesh (internal): an Assimp IOSystem that serves one in-memory file and nothing else.
//
// Importer::ReadFileFromMemory is not enough for untrusted OBJ files: its MemoryIOSystem hands
// any name starting with its magic file name back as the same buffer, and the OBJ importer, when
// an `mtllib` cannot be opened, falls back to "<magic>.mtl". So every OBJ with an mtllib was
// parsed again as a material library, and Assimp 5.2.5's MTL parser writes out of bounds on a
// `disp` or `map_*` line at the end of a file (tests/fuzz/crashers/fuzz_mesh/obj-mtllib-*.obj).
// Other names went to the default file system, so an OBJ could make polyview open any path.
// polyview uses no materials: with this IOSystem an mtllib is simply not found.
#pragma once

#include <assimp/IOSystem.hpp>

#include <string>
#include <vector>

namespace pv::mesh_detail {

class SingleFileIOSystem : public Assimp::IOSystem {
 public:
  // `bytes` must outlive the importer that owns this IOSystem.
  SingleFileIOSystem(const std::vector<unsigned char>& bytes, std::string name);

  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
  void Close(Assimp::IOStream* stream) override;

 private:
  const std::vector<unsigned char>& bytes_;
  std::string name_;
};

}  // namespace pv::mesh_detail
