// polyview core: the resource limits every reader and job checks before it allocates or starts
// work (issue 9). Inputs come from other people's machines: a claimed count, a 4^levels
// subdivision or a sweep typo must end in a clear message, never in exhausted memory or a job
// that runs for days. Each limit has a name; `--limit NAME=N` on any command, or
// POLYVIEW_LIMITS="NAME=N,NAME=N" in the environment, changes it (docs/LIMITS.md).
#pragma once

#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace pv {

// The largest image side polyview renders, reads at full size or is told of (an output, a view, an
// object movie's frames, a panorama kept on load): GL 4.5's least GL_MAX_TEXTURE_SIZE, so every
// image fits a texture and a framebuffer. Fixed, not a limit --limit changes.
inline constexpr int kMaxImageSide = 16384;

struct ResourceLimits {
  long long json_bytes = 64LL << 20;             // a scene file or object-movie manifest
  long long image_pixels = 16384LL * 16384LL;    // width x height an image file may claim (RGBA float: 4 GiB)
  long long mesh_bytes = (4LL << 30) - 1;        // a mesh file, or a .gz's decompressed stream
  long long mesh_vertices = 64LL << 20;          // vertices of one mesh as loaded
  long long mesh_triangles = 64LL << 20;         // triangles of one mesh, as loaded and after subdivision
  long long scene_vertices = 64LL << 20;         // vertices of all of a scene's meshes together
  long long scene_triangles = 64LL << 20;        // triangles of all of a scene's meshes together
  long long scene_mesh_bytes = (4LL << 30) - 1;  // bytes of all the mesh files a scene names, as stored
  long long job_items = 1'000'000;               // frames x sweep combinations in one job
  long long job_pixel_samples = 1LL << 40;       // width x height x samples x frames this run renders
};

// One limit's name, what it bounds, its default and the largest value it may be set to.
struct ResourceLimitInfo {
  std::string name;
  std::string bounds;
  long long default_value;
  long long maximum;
};

// The limits in force: the defaults, then POLYVIEW_LIMITS, then --limit.
const ResourceLimits& resource_limits();

// Every limit, in the order docs/LIMITS.md gives them.
std::vector<ResourceLimitInfo> resource_limit_infos();

// Applies "NAME=N" (N a positive integer up to the limit's maximum); throws InputError naming
// `source` (e.g. "--limit" or "POLYVIEW_LIMITS") and the name for anything else.
void set_resource_limit(const std::string& assignment, const std::string& source);

// Applies POLYVIEW_LIMITS ("NAME=N,NAME=N"; unset or empty: nothing).
void set_resource_limits_from_environment();

// Back to the defaults (tests).
void reset_resource_limits();

// Throws InputError(file, "", "out of memory reading WHAT (std::bad_alloc); expected ...").
[[noreturn]] void throw_out_of_memory(const std::string& file, const std::string& what);

// How a message names limit NAME: "the limit NAME = V (raise it with --limit NAME=N or
// POLYVIEW_LIMITS=NAME=N)", to follow "more than" or the like.
std::string limit_text(const std::string& name, long long limit);

// Runs `read`, a reader of `file`. A std::bad_alloc or std::length_error escaping it (a claim that
// no limit caught) becomes an InputError naming the file and `what` was read: bad input, exit 2,
// not a failure that a farm retries for ever.
template <class Read>
auto reading_within_memory(const std::string& file, const std::string& what, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw_out_of_memory(file, what);
  } catch (const std::length_error&) {
    throw_out_of_memory(file, what);
  }
}

}  // namespace pv
