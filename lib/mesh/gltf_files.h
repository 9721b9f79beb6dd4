// polyview mesh (internal): how tinygltf may open the external files (buffers, images) a .gltf
// names, and where in the file a failed one is named.
//
// tinygltf's own callbacks also look in the process's working directory, open any kind of file
// (a FIFO blocks the render for ever) and read it whole whatever its size. Ours look only in the
// glTF's folder, read only regular files within the mesh_bytes limit, and remember the failure
// so that the message can name the buffer ("/buffers/0/uri").
#pragma once

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pv::mesh_detail {

struct GltfFileAccess {
  std::string base_dir;  // the glTF's folder, as tinygltf joins it
  std::string failed;    // the last file that could not be read, and why
  std::string why;
};

// Callbacks reading through `access`, which must outlive the load.
tinygltf::FsCallbacks gltf_file_callbacks(GltfFileAccess& access);

// The JSON pointer of the buffer or image whose uri is `uri` in the glTF's JSON (for a GLB, its
// JSON chunk), or "" when there is none (or the JSON cannot be read).
std::string gltf_uri_place(const std::vector<unsigned char>& bytes, bool binary, const std::string& uri);

}  // namespace pv::mesh_detail
