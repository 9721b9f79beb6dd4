// polyview ibr: novel views of an object movie by t-DBVM, direction by
// direction: the triangle holding each direction is loaded from the prepare
// cache (computed and cached if it is not there), kept while a path stays in
// it, and morphed (eq. 4).
#pragma once

#include <deque>

#include "ibr/morph.h"
#include "ibr/prepare_cache.h"

namespace pv {

struct NovelViewOptions {
  PrepareOptions prepare;
  MorphOptions morph;
};

class NovelViews {
 public:
  // Triangulates `om`'s views (InputError for fewer than three or views on one
  // circle).
  NovelViews(ObjectMovie om, NovelViewOptions options, PrepareWarning warn);

  // The view from direction (pan, tilt), degrees, at the intrinsics of the
  // triangle's first view. Throws InputError naming the manifest and stating
  // the captured range when the direction is outside it.
  Image view(double pan, double tilt);

  // The prepared triangle `index` (from the cache, or computed), held as view()
  // holds it.
  const PreparedTriangle& prepared(int index) { return triangle(index); }

  const ObjectMovie& object_movie() const { return om_; }
  const ViewTriangulation& triangulation() const { return triangulation_; }
  int triangles_computed() const { return computed_; }  // loaded triangles that were not prepared

 private:
  const PreparedTriangle& triangle(int index);

  ObjectMovie om_;
  ViewTriangulation triangulation_;
  NovelViewOptions options_;
  PrepareWarning warn_;
  std::deque<PreparedTriangle> held_;  // most recent first, at most kHeld
  int computed_ = 0;
  static constexpr size_t kHeld = 4;
};

}  // namespace pv
