// polyview batch: output names. A pattern's placeholders are the frame ("####", "{frame}",
// "{frame:04d}"), the scene's name ("{name}"), the sweep ("{sweep}": key-value pairs) and each
// swept key by its name ("{fov_y}"). Every name must stay inside the pattern's output folder.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace pv {

struct OutputNameValues {
  int frame = 0;
  std::string scene_name;                                  // the scene file's stem
  std::vector<std::pair<std::string, std::string>> sweep;  // swept key -> value as text, in sweep order
};

// The folder every output of `pattern` must land in: the folder of its text before the first
// placeholder, lexically normalised.
std::string output_folder(const std::string& pattern);

// The pattern with its placeholders filled. Throws InputError naming `option` for an unknown or
// malformed placeholder, or a name that leaves the output folder ("..", a value with '/').
std::string expand_output_pattern(const std::string& pattern, const OutputNameValues& values,
                                  const std::string& option);

// Whether the pattern names the frame / the sweep, so outputs of different items differ.
bool pattern_has_frame(const std::string& pattern);

}  // namespace pv
