// polyview core: a file name's extension as every reader compares it, so that "Dragon.PLY" and
// "dragon.ply" name the same format everywhere.
#pragma once

#include <filesystem>
#include <string>

namespace pv {

// The extension with its dot, lower case (ASCII): "scene.JSON" -> ".json", "a.ply.GZ" -> ".gz".
std::string lower_extension(const std::filesystem::path& path);

}  // namespace pv
