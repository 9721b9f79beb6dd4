// Scene loading: JSON text -> validated Scene. One function per scene section.
#include <cmath>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

#include "camera/field_of_view.h"
#include "core/error.h"
#include "core/file_name.h"
#include "core/input_file.h"
#include "mesh/mesh.h"
#include "scene/data_folder.h"
#include "scene/json_fields.h"
#include "scene/scene.h"
#include "scene/scene_hash.h"
#include "scene/scene_readers.h"
#include "scene/scene_source.h"

namespace pv {
namespace {

// `output_option` (-o), when given, replaces /output/path and decides the format by its
// extension; what the scene sets must then fit that format (a PNG holds 8 or 16 bits).
OutputSettings read_output(JsonFields& f, const std::string& output_option) {
  OutputSettings o;
  o.width = f.integer("width", o.width, 1, kMaxImageSide);
  o.height = f.integer("height", o.height, 1, kMaxImageSide);
  o.samples = f.integer("samples", o.samples, 1, 64);
  o.background = f.vec4("background", o.background);
  o.path = f.path("path", o.path);
  const bool from_option = !output_option.empty();
  if (from_option) o.path = output_option;
  const bool format_given = f.has("format") && !from_option;
  o.format = f.choice("format", ImageFormat::Png);
  f.list_values<bool>(
      "aovs",
      [&](const Json& a, const std::string& at) {
        if (a == "weights") return o.aov_weights = true;
        if (a == "dominant") return o.aov_dominant = true;
        throw InputError(f.file(), at, "expected \"weights\" or \"dominant\"");
      },
      {.what = "\"weights\" and/or \"dominant\""});
  const bool depth_given = f.has("bit_depth");
  o.bit_depth = f.integer("bit_depth", 0, 8, 32);
  if (from_option)
    check_output_path(o, false, "-o", "");
  else
    check_output_path(o, format_given, f.file(), f.pointer());
  if (!depth_given) o.bit_depth = o.format == ImageFormat::Png ? 8 : 16;
  const bool ok =
      o.format == ImageFormat::Png ? (o.bit_depth == 8 || o.bit_depth == 16) : (o.bit_depth == 16 || o.bit_depth == 32);
  if (!ok)
    f.fail("bit_depth", "is " + std::to_string(o.bit_depth) +
                            (o.format == ImageFormat::Png ? "; expected 8 or 16 for PNG"
                                                          : "; expected 16 (half) or 32 (float) for EXR") +
                            (from_option ? " (the format of -o \"" + o.path + "\")" : ""));
  f.finish();
  return o;
}

}  // namespace

LinearCamera read_camera(JsonFields& f) {
  LinearCamera c;
  c.eye = f.vec3("eye", c.eye);
  c.center = f.vec3("center", c.center);
  c.up = f.vec3("up", c.up);
  c.fov_y = static_cast<float>(f.number("fov_y", c.fov_y));
  c.near = static_cast<float>(f.number("near", c.near));
  c.far = static_cast<float>(f.number("far", c.far));
  c.cop = f.vec2("cop", c.cop);
  if (!is_field_of_view(c.fov_y)) f.fail("fov_y", "is " + std::to_string(c.fov_y) + "; expected degrees in (0, 180)");
  if (!(c.near > 0.0f)) f.fail("near", "is " + std::to_string(c.near) + "; expected a distance > 0");
  if (!(c.far > c.near))
    f.fail("far", "is " + std::to_string(c.far) + "; expected a distance > near (" + std::to_string(c.near) + ")");
  const glm::vec3 view = c.center - c.eye;
  if (glm::length(view) < 1e-12f) f.fail("center", "equals eye; expected a point the camera looks at");
  if (glm::length(c.up) < 1e-12f) f.fail("up", "is the zero vector; expected a direction");
  if (glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) < 1e-6f)
    f.fail("up", "is parallel to the view direction (center - eye); expected a direction across it");
  return c;
}

namespace {

// ${NAME} in a path is replaced by the environment variable NAME (an unset one is an error),
// ${POLYVIEW_DATA} by the test data's folder, set or not (scene/data_folder.h); `data` says
// whether the path used it.
std::string expand_environment(const std::string& text, JsonFields& f, std::string_view key, bool& data) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "${") != 0) {
      out += text[i];
      continue;
    }
    const size_t end = text.find('}', i);
    if (end == std::string::npos) f.fail(key, "has an unterminated ${ in \"" + text + "\"; expected ${NAME}");
    const std::string name = text.substr(i + 2, end - i - 2);
    if (name == "POLYVIEW_DATA") {
      data = true;
      const DataFolder folder = polyview_data_folder();
      if (folder.path.empty())
        f.fail(key, "uses ${POLYVIEW_DATA}, which is not set, nor HOME for its default (" + default_data_folder_text() +
                        "); expected POLYVIEW_DATA set");
      out += folder.path;
    } else {
      const char* value = std::getenv(name.c_str());
      if (!value) f.fail(key, "uses ${" + name + "}, which is not set in the environment; expected it set");
      out += value;
    }
    i = end;
  }
  return out;
}

glm::mat4 read_transform(JsonFields& f) {
  if (f.has("matrix")) {
    const Json& m = *f.get("matrix");
    if (!m.is_array() || m.size() != 16)
      f.fail("matrix", "is not 16 numbers; expected 16 numbers (column-major, as glTF)");
    glm::mat4 out;
    for (int i = 0; i < 16; ++i) {
      const std::string at = json_pointer_append(f.pointer("matrix"), std::to_string(i));
      if (!m[i].is_number()) throw InputError(f.file(), at, "expected a number");
      require_finite(m[i].get<double>(), f.file(), at);
      out[i / 4][i % 4] = m[i].get<float>();
    }
    if (f.has("translate") || f.has("rotate") || f.has("scale"))
      f.fail("matrix", "cannot be combined with translate/rotate/scale; expected one or the other");
    return out;
  }
  const glm::vec3 translate = f.vec3("translate", glm::vec3(0.0f));
  glm::vec3 scale(1.0f);
  if (const Json* s = f.get("scale"); s && s->is_number())
    scale = glm::vec3(static_cast<float>(f.number("scale", 1.0)));
  else
    scale = f.vec3("scale", scale);
  if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
    f.fail("scale", "has a zero factor; expected non-zero scales");
  const glm::mat4 rotate(read_rotation(f, "rotate"));
  return glm::translate(glm::mat4(1.0f), translate) * rotate * glm::scale(glm::mat4(1.0f), scale);
}

}  // namespace

glm::mat3 read_rotation(JsonFields& f, std::string_view key) {
  const Json* r = f.get(key);
  if (!r) return glm::mat3(1.0f);
  JsonFields rf(*r, f.pointer(key), f.file());
  const glm::vec3 axis = rf.vec3("axis", glm::vec3(0.0f, 1.0f, 0.0f));
  const float degrees = static_cast<float>(rf.number("degrees", 0.0));
  rf.finish();
  if (glm::length(axis) < 1e-12f) rf.fail("axis", "is the zero vector; expected a direction");
  return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis)));
}

std::string read_input_file(JsonFields& f, std::string_view key, const std::filesystem::path& base_dir,
                            bool folder_ok) {
  const std::string given = f.path(key, "");
  if (given.empty())  // else the path would be base_dir, a folder that exists
    f.fail(key, std::string(f.get(key) ? "is empty" : "is missing") + "; expected the path of a " +
                    (folder_ok ? "file or folder" : "file") + " (relative to the scene file)");
  bool data = false;
  std::filesystem::path p = expand_environment(given, f, key, data);
  check_path_text(p.string(), f.file(), f.pointer(key));  // ${VAR} may have brought one
  if (p.is_relative()) p = base_dir / p;
  if (std::string why = regular_file_problem(p); !why.empty() && !(folder_ok && std::filesystem::is_directory(p))) {
    if (folder_ok && !std::filesystem::exists(p)) why = "file or folder not found: " + p.string();
    // A missing test asset: where the data folder is and how to fill it says what was expected.
    f.fail(key, why + (data ? "; " + missing_data_hint(polyview_data_folder())
                            : (folder_ok ? "; expected a regular file or a folder" : "; expected a regular file") +
                                  std::string(" (relative to the scene file)")));
  }
  p = p.lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "om/" names the folder "om"
  return p.string();
}

namespace {

MeshItem read_mesh(JsonFields& f, const std::filesystem::path& base_dir) {
  MeshItem m;
  const bool has_file = f.has("file"), has_procedural = f.has("procedural");
  if (has_file == has_procedural)
    f.fail(has_file ? "procedural" : "file", "expected exactly one of \"file\" or \"procedural\"");
  if (has_file) {
    m.file = read_input_file(f, "file", base_dir);
  } else {
    m.procedural = f.choice("procedural", "", procedural_mesh_names());
  }
  if (f.has("crease_angle")) {
    if (!has_file) f.fail("crease_angle", "is for meshes read from a file; expected it with \"file\" only");
    m.crease_angle = static_cast<float>(f.number("crease_angle", m.crease_angle));
    if (!(m.crease_angle >= 0.0f && m.crease_angle <= 180.0f))
      f.fail("crease_angle", "is " + std::to_string(m.crease_angle) + "; expected an angle in degrees from 0 to 180");
  }
  m.color = f.vec3("color", m.color);
  m.cull_back_faces = f.choice("back_faces", "draw", {"draw", "cull"}) == "cull";
  m.subdivide = f.integer("subdivide", 0, 0, 8);
  if (const Json* a = f.get("subdivide_adaptive")) {
    JsonFields af(*a, f.pointer("subdivide_adaptive"), f.file());
    m.adaptive_tolerance = static_cast<float>(af.number("tolerance", 0.5));
    if (!(m.adaptive_tolerance > 0.0f)) af.fail("tolerance", "is not positive; expected pixels > 0");
    m.adaptive_max_levels = af.integer("max_levels", m.adaptive_max_levels, 1, 8);
    af.finish();
  }
  if (const Json* t = f.get("transform")) {
    JsonFields tf(*t, f.pointer("transform"), f.file());
    m.transform = read_transform(tf);
    tf.finish();
  }
  f.finish();
  return m;
}

Light read_light(JsonFields& f) {
  Light l;
  l.type = f.choice("type", LightType::Directional);
  l.direction = f.vec3("direction", l.direction);
  l.color = f.vec3("color", l.color);
  l.intensity = static_cast<float>(f.number("intensity", l.intensity));
  f.finish();
  if (l.type == LightType::Directional && glm::length(l.direction) < 1e-12f)
    f.fail("direction", "is the zero vector; expected a direction towards the light");
  if (l.intensity < 0.0f) f.fail("intensity", "is negative; expected >= 0");
  return l;
}

// Calls read(fields) for every element of the array at `key`.

}  // namespace

void check_output_path(OutputSettings& o, bool format_given, const std::string& file, const std::string& pointer) {
  check_path_text(o.path, file, pointer + "/path");  // a NUL would cut the name before its extension
  const std::string ext = lower_extension(o.path);
  if (ext != ".png" && ext != ".exr")
    throw InputError(file, pointer + "/path", "\"" + o.path + "\" has no .png or .exr extension; expected one");
  const ImageFormat from_ext = ext == ".exr" ? ImageFormat::Exr : ImageFormat::Png;
  if (format_given && from_ext != o.format)
    throw InputError(file, pointer + "/format",
                     "disagrees with the extension of \"" + o.path + "\"; expected the same format");
  o.format = from_ext;
  if ((o.aov_weights || o.aov_dominant) && o.format != ImageFormat::Exr)
    throw InputError(file, pointer + "/aovs", "needs an EXR output; expected a .exr path, \"" + o.path + "\" is PNG");
}

Scene parse_scene(const Json& document, const std::string& file, const std::filesystem::path& base_dir,
                  const std::string& output_option) {
  Scene scene;
  scene.file = file;
  JsonFields root(document, "", file);
  {  // read when absent too: the defaults depend on the final format
    static const Json no_output = Json::object();
    const Json* o = root.get("output");
    JsonFields f(o ? *o : no_output, "/output", file);
    scene.output = read_output(f, output_option);
  }
  if (const Json* c = root.get("camera")) {
    JsonFields f(*c, "/camera", file);
    scene.camera = read_camera(f);
    f.finish();
  }
  read_singh_cameras(root, scene, base_dir);
  read_widgets(root, scene);
  read_panorama(root, scene);
  read_augmented(root, scene, base_dir);
  scene.meshes = root.list<MeshItem>("meshes", [&](JsonFields& f) { return read_mesh(f, base_dir); });
  const bool augmented = scene.mode == ProjectionMode::Augmented;
  if (scene.meshes.empty() && !augmented)
    root.fail("meshes", "expected an array of at least one mesh (or an \"augmented_panorama\")");
  if (augmented)
    scene.lights.clear();
  else if (root.has("lights"))
    scene.lights = root.list<Light>("lights", read_light);
  else
    scene.lights = {Light{LightType::Headlight}};
  if (scene.lights.size() > 8)
    root.fail("lights", "has " + std::to_string(scene.lights.size()) + " lights; expected at most 8");
  scene.ambient = root.vec3("ambient", scene.ambient);
  root.string("$schema", "");  // editors' schema reference, ignored
  root.finish();
  scene.hash = scene_hash(document);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  const SceneSource source = load_scene_source(path, {});
  return frame_scene(source, source.animation.start);
}

}  // namespace pv
