// polyview ibr: `om prepare`'s cache of t-DBVM's per-triangle work. For each
// triangle of an OM's views, the three inverse-depth maps (triangle_depth.h)
// live in OM/prepared/triangle_NNNN.exr, with triangle_NNNN.json saying what
// they were computed from (the views' images by sha256, angles and intrinsics,
// the radius, the options, the format version) and the EXR's sha256. A triangle
// whose record matches is reused; one whose EXR is missing, damaged or
// unreadable is recomputed with a warning; one made from other inputs is
// recomputed silently.
#pragma once

#include <functional>
#include <string>

#include "ibr/object_movie.h"
#include "ibr/prepared_triangle.h"
#include "ibr/triangle_depth.h"
#include "ibr/view_triangulation.h"

namespace pv {

inline constexpr const char* kPreparedFolder = "prepared";
inline constexpr int kPreparedVersion = 2;  // bumped when the depth maps' method changes

struct PrepareOptions {
  TriangleDepthOptions depth;
  bool force = false;  // recompute every triangle
};

using PrepareWarning = std::function<void(const std::string&)>;

// What a prepare run did.
struct PrepareSummary {
  int triangles = 0;
  int computed = 0;  // new or from changed inputs
  int repaired = 0;  // of computed: the cache was damaged (a warning was given)
  int reused = 0;
  double compute_seconds = 0.0;  // of the computed ones, all together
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
