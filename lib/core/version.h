// polyview core: the version string written into every output's metadata and printed by the CLI.
#pragma once

namespace pv {
inline constexpr const char* kPolyviewVersion = "0.1.0";
}  // namespace pv
