// Object movie manifest: JSON -> validated ObjectMovie, then every image's header checked.
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "core/resource_limits.h"
#include "ibr/object_movie.h"
#include "ibr/view_geometry.h"
#include "image/image_read.h"
#include "scene/json_fields.h"

namespace pv {
namespace {

// Two views closer than this (degrees between their directions) are the same direction.
constexpr double kSameDirectionDegrees = 1e-4;

double ranged(JsonFields& f, std::string_view key, double min, double max, const std::string& expected) {
  if (!f.has(key)) f.fail(key, "is missing; expected " + expected);
  const double v = f.number(key, 0.0);
  if (v < min || v > max) f.fail(key, "is " + std::to_string(v) + "; expected " + expected);
  return v;
}

Intrinsics read_intrinsics(JsonFields& f) {
  Intrinsics k;
  k.fx = ranged(f, "fx", 1e-9, 1e9, "a focal length in pixels > 0");
  k.fy = ranged(f, "fy", 1e-9, 1e9, "a focal length in pixels > 0");
  k.cx = ranged(f, "cx", -1e9, 1e9, "the principal point's x in pixels");
  k.cy = ranged(f, "cy", -1e9, 1e9, "the principal point's y in pixels");
  for (const char* key : {"width", "height"})
    if (!f.has(key)) f.fail(key, "is missing; expected the image's size in pixels");
  k.width = f.integer("width", 0, 1, kMaxImageSide);
  k.height = f.integer("height", 0, 1, kMaxImageSide);
  f.finish();
  return k;
}

OmView read_view(JsonFields& f) {
  OmView v;
  v.image = f.path("image", "");
  if (v.image.empty()) f.fail("image", "is missing or empty; expected the view's image file name");
  v.pan = ranged(f, "pan", -360.0, 360.0, "degrees in [-360, 360]");
  v.tilt = ranged(f, "tilt", -90.0, 90.0, "degrees in [-90, 90]");
  if (!f.has("intrinsics")) f.fail("intrinsics", "is missing; expected {fx, fy, cx, cy, width, height}");
  f.optional_object("intrinsics", [&](JsonFields& k) { v.intrinsics = read_intrinsics(k); });
  f.finish();
  return v;
}

// Three numbers as doubles (JsonFields' vectors are float), each located when wrong.
glm::dvec3 read_dvec3(JsonFields& f, std::string_view key, glm::dvec3 fallback) {
  const Json* v = f.get(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 3) f.fail(key, "expected an array of 3 numbers");
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    const std::string at = json_pointer_append(f.pointer(key), std::to_string(i));
    if (!(*v)[i].is_number()) throw InputError(f.file(), at, "expected a number");
    out[i] = (*v)[i].get<double>();
    require_finite(out[i], f.file(), at);
  }
  return out;
}

glm::dvec3 unit_vector(JsonFields& f, std::string_view key, glm::dvec3 fallback) {
  const glm::dvec3 v = read_dvec3(f, key, fallback);
  const double length = glm::length(v);
  if (!(length > 1e-9)) f.fail(key, "is a zero vector; expected a direction");
  return v / length;
}

ObjectFrame read_frame(JsonFields& f) {
  ObjectFrame frame;
  frame.origin = read_dvec3(f, "origin", frame.origin);
  frame.x = unit_vector(f, "x", frame.x);
  frame.z = unit_vector(f, "z", frame.z);
  if (std::abs(glm::dot(frame.x, frame.z)) > 1e-6)
    f.fail("z", "is not orthogonal to /object_frame/x; expected z up, x towards the camera at pan 0, tilt 0");
  f.finish();
  return frame;
}

CaptureRecord read_capture(JsonFields& f) {
  CaptureRecord c;
  c.source = f.path("source", "");
  c.jitter = f.number("jitter", 0.0);
  c.seed = f.integer("seed", 0, 0, 2147483647);
  f.finish();
  return c;
}

// Views must not repeat a direction (at the poles, pan does not matter). The directions are
// hashed into cells wider than the tolerance, so that each view is compared with those in its
// own and the neighbouring cells only. Comparing all pairs took 9 s of an 11 s om validate of
// 30,000 views; hashed, the whole validate takes 2.3 s.
void check_distinct_directions(const ObjectMovie& om) {
  const double limit = std::cos(glm::radians(kSameDirectionDegrees));
  const double cell = 2.0 * glm::radians(kSameDirectionDegrees);  // > the chord between same directions
  std::map<std::array<long long, 3>, std::vector<size_t>> cells;
  for (size_t j = 0; j < om.views.size(); ++j) {
    const glm::dvec3 dj = pan_tilt_direction(om.views[j].pan, om.views[j].tilt);
    const std::array<long long, 3> c{std::llround(dj.x / cell), std::llround(dj.y / cell), std::llround(dj.z / cell)};
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto near = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (near == cells.end()) continue;
          for (size_t i : near->second)
            if (glm::dot(dj, pan_tilt_direction(om.views[i].pan, om.views[i].tilt)) > limit)
              throw InputError(om.manifest, "/views/" + std::to_string(j),
                               "has the same direction as /views/" + std::to_string(i) + " (pan " +
                                   std::to_string(om.views[i].pan) + ", tilt " + std::to_string(om.views[i].tilt) +
                                   "); expected one view per direction");
        }
    cells[c].push_back(j);
  }
}

// Each image's header against its view and the first view: size, alpha.
void check_images(const ObjectMovie& om) {
  ImageHeader first;
  for (size_t i = 0; i < om.views.size(); ++i) {
    const OmView& v = om.views[i];
    const std::string at = "/views/" + std::to_string(i) + "/image";
    const std::filesystem::path path = om.folder / v.image;
    if (const std::string why = regular_file_problem(path); !why.empty())
      throw InputError(om.manifest, at, why + "; expected the view's image file (relative to the manifest)");
    ImageHeader h;
    try {
      h = read_image_header(path);
    } catch (const InputError& e) {
      throw with_context(e, om.manifest, at);
    }
    const std::string size = std::to_string(h.width) + "x" + std::to_string(h.height);
    if (i == 0)
      first = h;
    else if (h.width != first.width || h.height != first.height)
      throw InputError(om.manifest, at,
                       "\"" + v.image + "\" is " + size + " but /views/0's image is " + std::to_string(first.width) +
                           "x" + std::to_string(first.height) + "; expected every view the same size");
    if (h.width != v.intrinsics.width || h.height != v.intrinsics.height)
      throw InputError(om.manifest, at,
                       "\"" + v.image + "\" is " + size + " but /views/" + std::to_string(i) + "/intrinsics say " +
                           std::to_string(v.intrinsics.width) + "x" + std::to_string(v.intrinsics.height) +
                           "; expected the size the intrinsics say");
    if (!h.has_alpha)
      throw InputError(om.manifest, at,
                       "\"" + v.image + "\" has " + std::to_string(h.channels) +
                           " channels and no alpha; expected RGBA with the object's mask as alpha");
  }
}

}  // namespace

ObjectMovie parse_object_movie(const Json& document, const std::string& manifest, const std::filesystem::path& folder) {
  JsonFields root(document, "", manifest);
  ObjectMovie om;
  om.folder = folder;
  om.manifest = manifest;
  const std::string format = root.string("format", "");
  if (format != kManifestFormat) root.fail("format", "is \"" + format + "\"; expected \"" + kManifestFormat + "\"");
  const int version = root.integer("version", kManifestVersion, 1, kManifestVersion);
  om.radius = ranged(root, "radius", 1e-12, 1e12, "the acquisition sphere's radius > 0");
  if (root.has("base_z")) {
    om.has_base_z = true;
    om.base_z = ranged(root, "base_z", -om.radius, om.radius,
                       "the ORF z of the object's lowest point, within the acquisition sphere");
  }
  root.optional_object("object_frame", [&](JsonFields& f) { om.frame = read_frame(f); });
  root.optional_object("capture", [&](JsonFields& f) { om.capture = read_capture(f); });
  om.views = root.list<OmView>("views", read_view,
                               {.min = 1, .max = static_cast<size_t>(kMaxObjectMovieViews), .what = "views"});
  root.finish();
  if (version == 1)
    for (OmView& v : om.views) v.pan = -v.pan;  // counterclockwise then: the same cameras
  check_distinct_directions(om);
  return om;
}

ObjectMovie load_object_movie(const std::filesystem::path& path) {
  const std::filesystem::path manifest = std::filesystem::is_directory(path) ? path / kManifestName : path;
  return reading_within_memory(manifest.string(), "the object movie manifest", [&] {
    const Json document = read_json_file(manifest, "object movie manifest");
    ObjectMovie om = parse_object_movie(document, manifest.string(), manifest.parent_path());
    check_images(om);
    return om;
  });
}

}  // namespace pv
