// polyview core: what kind of thing an input path names, so that every reader (scene, mesh,
// image, manifest, tolerance, panorama) says "is a directory" or "is a FIFO", not "not found".
#pragma once

#include <filesystem>
#include <string>

namespace pv {

// "" when `path` is a regular file (or a link to one); else what it is instead: "file not found",
// "is a directory", "is a FIFO", "is a character device", "is a block device", "is a socket",
// "is a symbolic link to nothing", or "cannot be looked at (REASON)".
std::string not_a_regular_file(const std::filesystem::path& path);

// The same with the path in it, for a message located elsewhere (a scene's pointer): "" or
// "file not found: PATH", "PATH is a directory", ...
std::string regular_file_problem(const std::filesystem::path& path);

// Throws InputError(path, "", "<not_a_regular_file>; expected a regular file (<what>)") unless
// `path` is a regular file. `what` says what it should be: "the scene file", "a mesh file".
void require_regular_file(const std::filesystem::path& path, const std::string& what);

}  // namespace pv
