#include "mesh/gltf_files.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "core/json_depth.h"
#include "core/resource_limits.h"

namespace pv::mesh_detail {
namespace {

namespace fs = std::filesystem;

GltfFileAccess& access_of(void* user) { return *static_cast<GltfFileAccess*>(user); }

// Only names inside the glTF's folder search ("." would be the working directory).
bool inside_search(const std::string& path, const GltfFileAccess& a) {
  return !a.base_dir.empty() && path.compare(0, a.base_dir.size(), a.base_dir) == 0;
}

bool file_exists(const std::string& path, void* user) {
  std::error_code ec;
  return inside_search(path, access_of(user)) && fs::exists(path, ec);
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VAR: glTF URIs have none

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  GltfFileAccess& a = access_of(user);
  auto fail = [&](const std::string& why) {
    a.failed = path;
    a.why = why;
    if (err) *err = why;
    return false;
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail("not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) return fail(ec.message());
  const long long limit = resource_limits().mesh_bytes;
  if (size > static_cast<std::uintmax_t>(limit))
    return fail(std::to_string(size) + " bytes, more than " + limit_text("mesh_bytes", limit));
  std::ifstream in(path, std::ios::binary);
  out->resize(size);
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size)))
    return fail("read error");
  return true;
}

bool no_writes(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "polyview writes no glTF files";
  return false;
}

// The JSON text of a .gltf, or of a GLB's first chunk (its sizes already checked).
std::string json_text(const std::vector<unsigned char>& bytes, bool binary) {
  if (!binary) return std::string(bytes.begin(), bytes.end());
  if (bytes.size() < 20) return "";
  const std::size_t length = bytes[12] | bytes[13] << 8 | bytes[14] << 16 | static_cast<std::size_t>(bytes[15]) << 24;
  if (length > bytes.size() - 20) return "";
  return std::string(bytes.begin() + 20, bytes.begin() + 20 + static_cast<std::ptrdiff_t>(length));
}

}  // namespace

tinygltf::FsCallbacks gltf_file_callbacks(GltfFileAccess& access) {
  return {&file_exists, &expand_file_path, &read_whole_file, &no_writes, &access};
}

std::string gltf_uri_place(const std::vector<unsigned char>& bytes, bool binary, const std::string& uri) {
  const std::string text = json_text(bytes, binary);
  if (json_too_deep_at(text) != std::string::npos) return "";
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return "";
  for (const char* list : {"buffers", "images"}) {
    const auto at = j.find(list);
    if (at == j.end() || !at->is_array()) continue;
    for (std::size_t i = 0; i < at->size(); ++i) {
      const nlohmann::json& item = (*at)[i];
      if (!item.is_object()) continue;
      const auto u = item.find("uri");
      if (u != item.end() && u->is_string() && u->get<std::string>() == uri)
        return "/" + std::string(list) + "/" + std::to_string(i) + "/uri";
    }
  }
  return "";
}

}  // namespace pv::mesh_detail
