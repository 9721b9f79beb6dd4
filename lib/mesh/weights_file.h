// polyview mesh: per-vertex values from a text file, for Singh's painted weights when the mesh
// file carries none (one file per camera, one value per vertex, in the mesh's vertex order).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace pv {

// A weights file may take this many bytes per expected value, plus kWeightsFileSlackBytes, before
// it is refused unread: room for long numbers and comments, no room for exhausting memory.
inline constexpr std::size_t kWeightsFileBytesPerValue = 64;
inline constexpr std::size_t kWeightsFileSlackBytes = std::size_t{1} << 20;

// Reads exactly `expected_count` finite numbers. Numbers are separated by whitespace, commas or
// line breaks (runs of separators count as one); '#' starts a comment to the end of its line.
// Throws InputError naming the file, and the line where there is one, for a missing or
// unreadable file, one over the size bound above, a token that is not a number, NaN or infinity,
// a value beyond float's range, or a count other than expected_count.
std::vector<float> load_weights_file(const std::filesystem::path& path, std::size_t expected_count);

}  // namespace pv
