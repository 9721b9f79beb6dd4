// Binary mesh containers (GLB, binary STL): the sizes their headers claim against the file's
// real size, checked before a parser trusts them, so that a cut file is named with the byte
// offset of the claim it breaks.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "mesh/mesh_build.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {
namespace {

uint32_t le32(const std::vector<unsigned char>& b, std::size_t at) {
  return b[at] | b[at + 1] << 8 | b[at + 2] << 16 | static_cast<uint32_t>(b[at + 3]) << 24;
}

[[noreturn]] void fail(const std::string& file, std::size_t byte, const std::string& why) {
  throw InputError(file, "byte " + std::to_string(byte), "cannot read mesh: " + why);
}

}  // namespace

void check_glb_sizes(const std::vector<unsigned char>& bytes, const std::string& file) {
  const std::size_t size = bytes.size();
  if (size < 20) fail(file, 0, "GLB shorter than its 20-byte header (" + std::to_string(size) + " bytes)");
  if (le32(bytes, 0) != 0x46546C67u) fail(file, 0, "not a GLB file (no 'glTF' magic)");
  // Header (glTF 2.0 spec, "Binary glTF Layout"): magic, version, total length; then chunks of
  // length, type, data.
  const uint32_t length = le32(bytes, 8);
  if (length > size)
    fail(file, 8,
         "GLB header claims " + std::to_string(length) + " bytes but the file has " + std::to_string(size) +
             "; expected the whole file (truncated?)");
  for (std::size_t at = 12; at + 8 <= length;) {
    const std::size_t chunk = le32(bytes, at);
    if (chunk > length - at - 8)
      fail(file, at,
           "GLB chunk claims " + std::to_string(chunk) + " bytes but only " + std::to_string(length - at - 8) +
               " follow; expected the chunk within the file (truncated?)");
    at += 8 + chunk;
  }
}

void check_stl_sizes(const std::vector<unsigned char>& bytes, const std::string& file) {
  // Assimp's rule: a file of exactly 84 + 50 n bytes is binary, else one starting "solid" is ASCII.
  const std::size_t size = bytes.size();
  const std::string start(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(size, 5)));
  if (size >= 84 && 84 + 50 * std::size_t{le32(bytes, 80)} == size) {
    check_mesh_size(0, le32(bytes, 80), file, "byte 80");
    return;
  }
  if (start == "solid") return;
  if (size < 84) fail(file, 0, "neither ASCII STL nor binary STL; expected 'solid' or an 84-byte binary header");
  const uint32_t count = le32(bytes, 80);
  fail(file, 80,
       "binary STL claims " + std::to_string(count) + " triangles (" + std::to_string(84 + 50 * std::size_t{count}) +
           " bytes) but the file has " + std::to_string(size) + "; expected 84 + 50 bytes a triangle");
}

}  // namespace pv::mesh_detail
