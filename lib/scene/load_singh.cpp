// Scene loading, Singh's section: exploratory cameras with viewports and influences.
#include <string>

#include "core/error.h"
#include "scene/scene_readers.h"

namespace pv {
namespace {

Viewport read_viewport(JsonFields& f) {
  Viewport v;
  v.sx = static_cast<float>(f.number("sx", v.sx));
  v.sy = static_cast<float>(f.number("sy", v.sy));
  v.tx = static_cast<float>(f.number("tx", v.tx));
  v.ty = static_cast<float>(f.number("ty", v.ty));
  v.z0 = static_cast<float>(f.number("z0", v.z0));
  v.z1 = static_cast<float>(f.number("z1", v.z1));
  f.finish();
  if (v.sx == 0.0f) f.fail("sx", "is 0; expected a non-zero scale (negative mirrors)");
  if (v.sy == 0.0f) f.fail("sy", "is 0; expected a non-zero scale (negative mirrors)");
  return v;
}

Dropoff read_dropoff(JsonFields& f) {
  Dropoff d;
  d.enabled = true;
  d.intensity = static_cast<float>(f.number("intensity", d.intensity));
  d.radius = static_cast<float>(f.number("radius", d.radius));
  d.decay = static_cast<float>(f.number("decay", d.decay));
  f.finish();
  if (d.intensity < 0.0f) f.fail("intensity", "is negative; expected >= 0");
  if (!(d.radius > 0.0f)) f.fail("radius", "is " + std::to_string(d.radius) + "; expected > 0");
  if (!(d.decay > 0.0f)) f.fail("decay", "is " + std::to_string(d.decay) + "; expected > 0");
  return d;
}

Painted read_painted(JsonFields& f, const std::filesystem::path& base_dir) {
  Painted p;
  p.enabled = true;
  p.intensity = static_cast<float>(f.number("intensity", p.intensity));
  if (p.intensity < 0.0f) f.fail("intensity", "is negative; expected >= 0");
  const bool has_attribute = f.has("attribute"), has_file = f.has("file");
  if (has_attribute == has_file)
    f.fail(has_file ? "attribute" : "file",
           "expected exactly one of \"attribute\" (a mesh vertex scalar) or \"file\" (a weights file)");
  if (has_attribute) {
    p.attribute = f.string("attribute", "");
    if (p.attribute.empty()) f.fail("attribute", "is empty; expected the name of a vertex scalar of the meshes");
  } else {
    p.file = read_input_file(f, "file", base_dir);
  }
  f.finish();
  return p;
}

ExploratoryCamera read_exploratory_camera(JsonFields& f, const std::filesystem::path& base_dir) {
  ExploratoryCamera e;
  e.camera = read_camera(f);
  if (const Json* v = f.get("viewport")) {
    JsonFields vf(*v, f.pointer("viewport"), f.file());
    e.viewport = read_viewport(vf);
  }
  e.base = static_cast<float>(f.number("base", e.base));
  if (e.base < 0.0f) f.fail("base", "is negative; expected a weight >= 0");
  if (const Json* d = f.get("positional")) {
    JsonFields df(*d, f.pointer("positional"), f.file());
    e.positional = read_dropoff(df);
  }
  if (const Json* d = f.get("directional")) {
    JsonFields df(*d, f.pointer("directional"), f.file());
    e.directional = read_dropoff(df);
  }
  if (const Json* d = f.get("painted")) {
    JsonFields pf(*d, f.pointer("painted"), f.file());
    e.painted = read_painted(pf, base_dir);
  }
  f.finish();
  return e;
}

}  // namespace

void read_singh_cameras(JsonFields& root, Scene& scene, const std::filesystem::path& base_dir) {
  if (!root.has("cameras")) {
    for (const char* key : {"master", "blend"})
      if (root.has(key)) root.fail(key, "needs \"cameras\"; expected it only with Singh's cameras");
    if (root.has("lighting") && !root.has("widgets") && !root.has("panorama"))
      root.fail("lighting", "needs \"cameras\", \"widgets\" or \"panorama\"; expected it only with one of them");
    // Widgets and keyframe panoramas light each vertex as the camera that draws it sees it: an
    // unwrapped piece shows its front faces shaded like the rest of the model (widgets paper,
    // Figs. 3, 6, 20), where world lighting leaves it facing away from every light.
    const bool local_cameras = root.has("widgets") || root.has("panorama");
    scene.lighting = root.choice("lighting", local_cameras ? SinghLighting::Blended : SinghLighting::World);
    const bool aovs = scene.output.aov_weights || scene.output.aov_dominant;
    if (aovs && !root.has("widgets"))
      root.fail("output", "has \"aovs\", which need \"cameras\" or \"widgets\"; expected one of them, or no aovs");
    return;
  }
  if (root.has("camera"))
    root.fail("cameras",
              "cannot be combined with \"camera\"; expected one of them: the master of \"cameras\" is the camera");
  scene.cameras = root.list<ExploratoryCamera>(
      "cameras", [&](JsonFields& f) { return read_exploratory_camera(f, base_dir); },
      {.min = 1, .max = 16, .what = "exploratory cameras"});
  scene.master = root.integer("master", 0, 0, static_cast<int>(scene.cameras.size()) - 1);
  scene.blend = root.choice("blend", BlendMode::Camera);
  scene.lighting = root.choice("lighting", SinghLighting::World);
  scene.camera = scene.cameras[static_cast<size_t>(scene.master)].camera;
  scene.mode = ProjectionMode::Singh;
}

}  // namespace pv
