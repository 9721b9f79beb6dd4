// polyview ibr: `om prepare`'s cache of t-DBVM's per-triangle work. For each
// triangle of an OM's views, the three inverse-depth maps (triangle_depth.h)
// live in a cache folder (OM/prepared, see prepare_cache_folders) as
// triangle_NNNN.exr, with triangle_NNNN.json saying what they were computed
// from (the views' images by sha256, angles and intrinsics, the radius, the
// options, the format version) and the EXR's sha256. A triangle whose record
// matches is reused; one whose EXR is missing, damaged or unreadable is
// recomputed with a warning; one made from other inputs is recomputed silently.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ibr/object_movie.h"
#include "ibr/prepared_triangle.h"
#include "ibr/triangle_depth.h"
#include "ibr/view_triangulation.h"

namespace pv {

inline constexpr const char* kPreparedFolder = "prepared";
inline constexpr int kPreparedVersion = 2;  // bumped when the depth maps' method changes

// The process's --cache DIR ("" = none), for the caches made deep inside a render (an augmented
// scene's object movies), as --limit sets the process's limits.
void set_default_cache_root(const std::filesystem::path& root);
const std::filesystem::path& default_cache_root();

struct PrepareOptions {
  TriangleDepthOptions depth;
  bool force = false;  // recompute every triangle
  // --cache DIR: entries are written to DIR/KEY (prepare_cache_folders); "" = none given.
  std::filesystem::path cache_root = default_cache_root();
};

// Where a triangle's entries are looked for and written.
struct CacheFolders {
  std::filesystem::path write;              // computed entries go here
  std::vector<std::filesystem::path> read;  // looked in, in this order; `write` is one of them
};

// OM/prepared, when it exists, is looked in first: a cache shipped in a read-only asset store is
// used as is. Computed entries are written to cache_root/KEY when a root is given (--cache),
// else to OM/prepared when the OM's folder can be written, else to the per-user cache
// $XDG_CACHE_HOME/polyview/KEY (~/.cache/polyview/KEY without XDG_CACHE_HOME). Throws
// RuntimeFailure when a per-user cache is needed and neither variable is set.
CacheFolders prepare_cache_folders(const ObjectMovie& om, const std::filesystem::path& cache_root);

// The name of an OM's folder in a shared cache: its folder's name and 16 hex digits of the sha256
// of its manifest's bytes and each view image's name, size and modification time. Sizes and times
// rather than the images' sha256: a stat per view instead of reading every image on every run;
// each entry's record still holds its three images' sha256, so a key that misses a change (an
// image rewritten with its old size and time) only reuses a folder, never a stale entry.
std::string object_movie_key(const ObjectMovie& om);

using PrepareWarning = std::function<void(const std::string&)>;

// What a prepare run did.
struct PrepareSummary {
  int triangles = 0;
  int computed = 0;  // new or from changed inputs
  int repaired = 0;  // of computed: the cache was damaged (a warning was given)
  int reused = 0;
  double compute_seconds = 0.0;  // of the computed ones, all together
  std::filesystem::path cache;   // where computed entries went (CacheFolders::write)
};

// Prepares every triangle. `on_triangle(done, count)` reports progress; `warn`
// gets one line per damaged cache entry. Throws InputError for a bad OM,
// RuntimeFailure when the cache cannot be written.
PrepareSummary prepare_object_movie(const ObjectMovie& om, const ViewTriangulation& triangulation,
                                    const PrepareOptions& options, const std::function<void(int, int)>& on_triangle,
                                    const PrepareWarning& warn);

// One triangle, ready to morph: its rectification, the views and their
// rectified images, and the depth maps from the cache, computed and cached
// first when missing, stale or damaged.
PreparedTriangle load_prepared_triangle(const ObjectMovie& om, const ViewTriangulation& triangulation, int triangle,
                                        const PrepareOptions& options, const PrepareWarning& warn,
                                        bool* computed = nullptr);

}  // namespace pv
