// polyview batch: frame lists as render farms write them ("0-99", "0-99:5", "1,3,7-9"), parsed
// into the ordered frames to render. Like Blender's --frame-start/--frame-jump, in one string.
#pragma once

#include <string>
#include <vector>

namespace pv {

// Parses a comma-separated list of N, A-B (inclusive) and A-B:STEP (STEP > 0). Frames keep the
// order given; a frame listed twice is an error (it would be rendered, and written, twice).
// Throws InputError naming `option` and the offending item.
std::vector<int> parse_frame_list(const std::string& text, const std::string& option = "--frames");

// "0-99:5"-style description of a list for logs: consecutive runs collapsed.
std::string describe_frames(const std::vector<int>& frames);

}  // namespace pv
