// Scene loading, the augmented-panorama section: the panorama, the browsing view, SRFs from four
// clicks, placements of object movies with their shadows, close-ups and the hop (docs/AUGMENTED.md).
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "camera/field_of_view.h"
#include "core/error.h"
#include "scene/scene_readers.h"

namespace pv {
namespace {

constexpr size_t kMaxPlacements = 64;

// pan, tilt, fov_y | focal_px; width and height when `sized` (a view points were clicked in).
DewarpedView read_view(JsonFields& f, bool sized) {
  DewarpedView v;
  v.pan = f.number("pan", v.pan);
  v.tilt = f.number("tilt", v.tilt);
  if (f.has("fov_y") && f.has("focal_px")) f.fail("focal_px", "cannot be combined with fov_y; expected one of them");
  v.fov_y = f.number("fov_y", v.fov_y);
  v.focal_px = f.number("focal_px", v.focal_px);
  if (!(std::abs(v.pan) <= 360.0)) f.fail("pan", "is " + std::to_string(v.pan) + "; expected degrees in [-360, 360]");
  if (!(std::abs(v.tilt) <= 90.0)) f.fail("tilt", "is " + std::to_string(v.tilt) + "; expected degrees in [-90, 90]");
  if (!is_field_of_view(v.fov_y)) f.fail("fov_y", "is " + std::to_string(v.fov_y) + "; expected degrees in (0, 180)");
  if (!(v.focal_px >= 0.0 && v.focal_px < 1e7) || (f.has("focal_px") && v.focal_px == 0.0))
    f.fail("focal_px", "is " + std::to_string(v.focal_px) + "; expected a focal length in pixels > 0");
  if (sized) {
    if (!f.has("width") || !f.has("height"))
      f.fail(f.has("width") ? "height" : "width", "is missing; expected the size the points were clicked at");
    v.width = f.integer("width", 0, 1, kMaxImageSide);
    v.height = f.integer("height", 0, 1, kMaxImageSide);
  }
  f.finish();
  return v;
}

DewarpedView read_view_at(JsonFields& f, std::string_view key, bool sized) {
  const Json* value = f.get(key);
  if (!value) f.fail(key, "is missing; expected a view {pan, tilt, fov_y, width, height}");
  JsonFields vf(*value, f.pointer(key), f.file());
  return read_view(vf, sized);
}

// Four pixel positions [[x, y], ...] inside a width x height view.
std::array<glm::dvec2, 4> read_points(JsonFields& f, std::string_view key, const DewarpedView& view) {
  const Json* list = f.get(key);
  if (!list || !list->is_array() || list->size() != 4) f.fail(key, "expected four points [[x, y], ...] in pixels");
  std::array<glm::dvec2, 4> out;
  for (size_t i = 0; i < 4; ++i) {
    const std::string at = json_pointer_append(f.pointer(key), std::to_string(i));
    const Json& p = (*list)[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(f.file(), at, "expected a point [x, y] in pixels");
    out[i] = {p[0].get<double>(), p[1].get<double>()};
    require_finite(out[i].x, f.file(), at);
    require_finite(out[i].y, f.file(), at);
    if (out[i].x < -0.5 || out[i].y < -0.5 || out[i].x > view.width - 0.5 || out[i].y > view.height - 0.5)
      throw InputError(f.file(), at,
                       "is outside the " + std::to_string(view.width) + "x" + std::to_string(view.height) +
                           " view; expected pixels inside it");
  }
  return out;
}

SrfSpec read_srf(JsonFields& f) {
  SrfSpec s;
  s.id = f.string("id", "");
  if (s.id.empty()) f.fail("id", "is missing; expected a name placements refer to");
  s.view = read_view_at(f, "view", true);
  s.points = read_points(f, "points", s.view);
  s.left_handed = f.choice("solution", "right_handed", {"right_handed", "left_handed"}) == "left_handed";
  f.finish();
  return s;
}

glm::dvec3 to_dvec3(const glm::vec3& v) { return {v.x, v.y, v.z}; }

ShadowSpec read_shadow(JsonFields& f) {
  ShadowSpec s;
  s.enabled = true;
  s.light = to_dvec3(f.vec3("light", glm::vec3(s.light)));
  if (glm::length(s.light) < 1e-9) f.fail("light", "is the zero vector; expected a direction towards the light");
  s.light = glm::normalize(s.light);
  s.plane = f.choice("plane", ShadowPlane::XY);
  const int axis = s.plane == ShadowPlane::YZ ? 0 : s.plane == ShadowPlane::XZ ? 1 : 2;
  if (std::abs(s.light[axis]) < 0.05)
    f.fail("light", "is nearly parallel to the " + std::string(enum_name(s.plane)) +
                        " plane; expected a light that casts onto it");
  s.opacity = f.number("opacity", s.opacity);
  if (!(s.opacity >= 0.0 && s.opacity <= 1.0)) f.fail("opacity", "expected a value in [0, 1]");
  s.softness = f.number("softness", s.softness);
  if (!(s.softness >= 0.0 && s.softness <= 0.5))
    f.fail("softness", "expected a fraction of the map's height in [0, 0.5]");
  f.finish();
  return s;
}

int find_id(JsonFields& f, std::string_view key, const std::vector<std::string>& ids, const std::string& what) {
  const std::string id = f.string(key, "");
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return static_cast<int>(i);
  std::string known;
  for (const std::string& i : ids) known += (known.empty() ? "" : ", ") + i;
  const std::string expected = ids.empty() ? "; there are none (expected one)" : "; expected one of: " + known;
  if (!f.get(key)) f.fail(key, "is missing" + expected);
  const std::string near = nearest_name(id, ids);
  f.fail(key, "\"" + id + "\" names no " + what + (near.empty() ? "" : " (did you mean \"" + near + "\"?)") + expected);
}

OmPlacement read_placement(JsonFields& f, const std::vector<std::string>& srf_ids,
                           const std::filesystem::path& base_dir) {
  OmPlacement p;
  p.object_movie = read_input_file(f, "object_movie", base_dir, true);
  if (std::filesystem::is_regular_file(p.object_movie))
    p.object_movie = std::filesystem::path(p.object_movie).parent_path();
  p.srf = find_id(f, "srf", srf_ids, "SRF of /augmented_panorama/srfs");
  const glm::vec2 position = f.vec2("position", glm::vec2(0.0f));
  p.position = {position.x, position.y};
  p.scale = f.number("scale", p.scale);
  if (!(p.scale > 0.0 && p.scale < 1e9)) f.fail("scale", "expected SRF units per object-movie unit > 0");
  p.yaw = f.number("yaw", p.yaw);
  p.rotation = glm::dmat3(read_rotation(f, "rotation"));
  p.has_base_z = f.has("base_z");
  p.base_z = f.number("base_z", 0.0);
  p.views = f.choice("views", OmViewChoice::Morph);
  if (const Json* shadow = f.get("shadow")) {
    JsonFields sf(*shadow, f.pointer("shadow"), f.file());
    p.shadow = read_shadow(sf);
  }
  f.finish();
  return p;
}

CloseUpSpec read_close_up(JsonFields& f, const std::filesystem::path& base_dir) {
  CloseUpSpec c;
  c.id = f.string("id", "");
  if (c.id.empty()) f.fail("id", "is missing; expected a name the hop refers to");
  c.image = read_input_file(f, "image", base_dir);
  // The close-up's own size is only known once it is read: its points are checked then.
  DewarpedView unbounded;
  unbounded.width = unbounded.height = kMaxImageSide;
  c.image_points = read_points(f, "image_points", unbounded);
  c.view = read_view_at(f, "view", true);
  c.view_points = read_points(f, "view_points", c.view);
  f.finish();
  return c;
}

}  // namespace

void read_augmented(JsonFields& root, Scene& scene, const std::filesystem::path& base_dir) {
  const Json* value = root.get("augmented_panorama");
  if (!value) return;
  for (const char* other : {"camera", "cameras", "widgets", "panorama", "meshes", "lights", "ambient"})
    if (root.has(other))
      root.fail(other,
                "cannot be combined with \"augmented_panorama\"; expected one of them: an augmented panorama draws a "
                "panorama and object movies");
  scene.mode = ProjectionMode::Augmented;
  AugmentedScene& a = scene.augmented;
  JsonFields f(*value, root.pointer("augmented_panorama"), root.file());
  a.panorama = read_input_file(f, "panorama", base_dir);
  a.cylindrical = f.choice("projection", "equirectangular", {"equirectangular", "cylindrical"}) == "cylindrical";
  a.vfov = f.number("vfov", 0.0);
  if (!(a.vfov == 0.0 || is_field_of_view(a.vfov)))
    f.fail("vfov", "expected degrees in (0, 180), or 0 for the aspect's");
  if (a.vfov != 0.0 && !a.cylindrical)
    f.fail("vfov", "applies to a cylindrical panorama only; expected it with \"projection\": \"cylindrical\"");
  a.exposure = f.number("exposure", 0.0);
  if (!(std::abs(a.exposure) <= 64.0)) f.fail("exposure", "expected EV in [-64, 64]");
  a.view = read_view_at(f, "view", false);
  a.view.width = scene.output.width;
  a.view.height = scene.output.height;
  a.srfs = f.list<SrfSpec>("srfs", read_srf, {.max = kMaxPlacements, .what = "SRFs"});
  std::vector<std::string> srf_ids;
  for (size_t i = 0; i < a.srfs.size(); ++i) {
    for (const std::string& id : srf_ids)
      if (id == a.srfs[i].id)
        throw InputError(root.file(), f.pointer("srfs") + "/" + std::to_string(i) + "/id",
                         "\"" + id + "\" is used twice; expected unique ids");
    srf_ids.push_back(a.srfs[i].id);
  }
  a.placements = f.list<OmPlacement>(
      "placements", [&](JsonFields& pf) { return read_placement(pf, srf_ids, base_dir); },
      {.max = kMaxPlacements, .what = "placements"});
  a.close_ups = f.list<CloseUpSpec>(
      "close_ups", [&](JsonFields& cf) { return read_close_up(cf, base_dir); },
      {.max = kMaxPlacements, .what = "close-ups"});
  std::vector<std::string> close_up_ids;
  for (const CloseUpSpec& c : a.close_ups) close_up_ids.push_back(c.id);
  if (const Json* hop = f.get("hop")) {
    JsonFields hf(*hop, f.pointer("hop"), f.file());
    a.hop.close_up = find_id(hf, "close_up", close_up_ids, "close-up of /augmented_panorama/close_ups");
    a.hop.progress = hf.number("progress", 0.0);
    if (!(a.hop.progress >= 0.0 && a.hop.progress <= 1.0))
      hf.fail("progress", "is " + std::to_string(a.hop.progress) + "; expected a value in [0, 1]");
    hf.finish();
  }
  f.finish();
}

}  // namespace pv
