// An Assimp IOSystem serving one in-memory file, read-only; see assimp_single_file_io.h.
#include "mesh/assimp_single_file_io.h"

#include <assimp/MemoryIOWrapper.h>

#include <cstring>

namespace pv::mesh_detail {

SingleFileIOSystem::SingleFileIOSystem(const std::vector<unsigned char>& bytes, std::string name)
    : bytes_(bytes), name_(std::move(name)) {}

bool SingleFileIOSystem::Exists(const char* file) const { return file && name_ == file; }

Assimp::IOStream* SingleFileIOSystem::Open(const char* file, const char* mode) {
  if (!Exists(file) || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
  return new Assimp::MemoryIOStream(bytes_.data(), bytes_.size());  // does not own the bytes
}

void SingleFileIOSystem::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace pv::mesh_detail
