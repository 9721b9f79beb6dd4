#include "scene/mesh_quick_look.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "core/file_name.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace pv {
namespace {

using Json = nlohmann::json;

// Six significant digits: the printed scene reads like one written by hand, and it parses back
// to the same doubles, so the scene and the quick look hash alike.
double tidy(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return std::strtod(text, nullptr);
}

Json tidy_vec3(glm::dvec3 v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }

// The width / height of the image the overrides make, from a copy of the document with them
// applied; an override that does not apply is left to the scene path, which reports it.
double output_aspect(const Json& document, const std::vector<ValueOverride>& overrides) {
  Json probe = document;
  for (const ValueOverride& o : overrides) {
    try {
      apply_override(probe, o, "");
    } catch (const InputError&) {  // reported by the scene path
    }
  }
  const Json output = probe.value("output", Json::object());
  const Json width = output.is_object() ? output.value("width", Json()) : Json();
  const Json height = output.is_object() ? output.value("height", Json()) : Json();
  const double w = width.is_number() ? width.get<double>() : OutputSettings{}.width;
  const double h = height.is_number() ? height.get<double>() : OutputSettings{}.height;
  return w > 0.0 && h > 0.0 ? w / h : 1.0;
}

// The camera that fits the bounding sphere (center c, radius r) into the narrower of the two
// fields of view with the margin, seen from `direction` (unit, from the center to the eye).
Json framing_camera(glm::dvec3 c, double r, glm::dvec3 direction, glm::dvec3 up, double aspect) {
  const double half_v = glm::radians(kQuickLookFovY / 2.0);
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double distance = kQuickLookMargin * r / std::sin(std::min(half_v, half_h));
  return Json{{"eye", tidy_vec3(c + distance * direction)},
              {"center", tidy_vec3(c)},
              {"up", tidy_vec3(up)},
              {"fov_y", kQuickLookFovY},
              {"near", tidy((distance - r) / 2.0)},  // the sphere stays clear of both planes all round
              {"far", tidy((distance + r) * 2.0)}};
}

}  // namespace

const std::vector<std::pair<std::string, QuickLookUp>>& quick_look_up_names() {
  static const std::vector<std::pair<std::string, QuickLookUp>> names = {
      {"auto", QuickLookUp::Auto}, {"y", QuickLookUp::Y}, {"z", QuickLookUp::Z}};
  return names;
}

std::string quick_look_name(const std::filesystem::path& mesh_file) {
  std::filesystem::path name = mesh_file.filename();
  if (lower_extension(name) == ".gz") name = name.stem();
  std::string text = name.stem().string();
  for (char& ch : text)
    if (ch == '#' || ch == '{' || ch == '}') ch = '_';
  return text.empty() ? "mesh" : text;
}

QuickLookUp quick_look_up(QuickLookUp up, const std::filesystem::path& mesh_file, glm::vec3 extent) {
  if (up != QuickLookUp::Auto) return up;
  std::filesystem::path name = mesh_file.filename();
  if (lower_extension(name) == ".gz") name = name.stem();
  const std::string ext = lower_extension(name);
  if (ext == ".gltf" || ext == ".glb") return QuickLookUp::Y;
  const float ratio = static_cast<float>(kQuickLookZUpRatio);
  // Tall in Z and no deeper (Y) than wide (X), as a thing standing Z-up is; a Y-up animal or
  // vehicle long along Z is taller (Y) than it is wide (X): assimp's Wuson.stl, 0.9 x 1.5 x 3.2.
  const bool tall_in_z = extent.z > ratio * extent.x && extent.z > ratio * extent.y;
  return tall_in_z && extent.y <= extent.x ? QuickLookUp::Z : QuickLookUp::Y;
}

Json quick_look_scene(const std::filesystem::path& mesh_file, const QuickLookOptions& options,
                      const std::vector<ValueOverride>& overrides) {
  const std::string file = mesh_file.string();
  const std::string absolute = std::filesystem::absolute(mesh_file).lexically_normal().string();
  if (absolute.find("${") != std::string::npos)
    throw InputError(file, "", "the path holds \"${\", which a scene reads as an environment variable; rename it");
  const Bounds b = mesh_bounds(load_mesh_file(mesh_file));
  const glm::dvec3 lo(b.min), hi(b.max);
  const glm::dvec3 center = (lo + hi) / 2.0;
  const double radius = glm::length(hi - lo) / 2.0;
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(file, "", "all vertices lie at one point; expected a mesh with an extent to frame");

  const bool z_up = quick_look_up(options.up, mesh_file, b.max - b.min) == QuickLookUp::Z;
  const double e = glm::radians(kQuickLookElevation);
  // From the front, a little above: +Z for Y-up meshes, -Y (Blender's front view) for Z-up ones.
  const glm::dvec3 up = z_up ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  const glm::dvec3 direction =
      z_up ? glm::dvec3(0, -std::cos(e), std::sin(e)) : glm::dvec3(0, std::sin(e), std::cos(e));

  const std::string name = quick_look_name(mesh_file);
  const OutputSettings defaults;
  Json scene = {{"output",
                 {{"width", defaults.width},
                  {"height", defaults.height},
                  {"path", name + (options.turntable > 0 ? "_####.png" : ".png")}}},
                {"meshes", Json::array({Json{{"file", absolute}}})}};
  scene["camera"] = framing_camera(center, radius, direction, up, output_aspect(scene, overrides));
  if (options.turntable > 0)
    // The orbit ends at frame N, one step after the last frame: frame k is at 360 k / N degrees.
    scene["animation"] = {{"start", 0},
                          {"end", options.turntable - 1},
                          {"orbits", Json::array({Json{{"camera", "/camera"},
                                                       {"center", tidy_vec3(center)},
                                                       {"axis", tidy_vec3(up)},
                                                       {"degrees", 360},
                                                       {"start", 0},
                                                       {"end", options.turntable}}})}};
  return scene;
}

}  // namespace pv
