// polyview scene: the plain structs a JSON scene file loads into (keys = field names), and the
// loader that validates it. Every rule is checked before any GL work starts.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "camera/camera.h"
#include "camera/widget_kind.h"
#include "core/resource_limits.h"  // kMaxImageSide
#include "scene/augmented_scene.h"
#include "image/image.h"
#include "scene/projection_mode.h"

namespace pv {

struct OutputSettings {
  int width = 640;                          // pixels, 1..16384
  int height = 480;                         // pixels, 1..16384
  int samples = 4;                          // multisamples per pixel, 1..64
  glm::vec4 background{0.0f};               // linear RGBA; alpha 0 = transparent (alpha = coverage)
  ImageFormat format = ImageFormat::Png;    // from "format", else from the path's extension
  int bit_depth = 8;                        // PNG: 8 | 16; EXR: 16 (half) | 32 (float)
  std::string path = "out/frame_####.png";  // relative to the working directory; '#' run = frame number
  // "aovs": extra EXR channels of Singh scenes, so a user can see which camera drew what.
  bool aov_weights = false;   // "weights": singh.w0..w{n-1}, each camera's interpolated weight
  bool aov_dominant = false;  // "dominant": singh.dominant, the index of the largest weight (-1: background)
};

struct MeshItem {
  std::string file;              // resolved path (relative paths are taken from the scene file's folder)
  std::string procedural;        // "sphere" | "box" | "helix" | "knotted_mug" when there is no file
  glm::mat4 transform{1.0f};     // object -> world: translate * rotate * scale, or "matrix"
  glm::vec3 color{0.8f};         // linear RGB base color
  bool cull_back_faces = false;  // "back_faces": "draw" (default, two-sided) | "cull" (closed meshes, ~2x faster)
  int subdivide = 0;             // uniform subdivision levels (each: 4x the triangles), 0..8
  // "subdivide_adaptive": after the uniform levels, split the triangles whose edges bend under
  // Singh's projection by more than tolerance pixels (edge midpoint against projected midpoint).
  float adaptive_tolerance = 0.0f;  // pixels, > 0; 0 = off
  int adaptive_max_levels = 4;      // passes, 1..8
  // "crease_angle": a file that arrives as a triangle soup (STL; triangles sharing no vertex) is
  // welded with smooth normals, edges whose faces turn more than this staying hard (mesh.h).
  float crease_angle = 60.0f;  // degrees, 0..180
};

enum class LightType { Directional, Headlight };
inline constexpr const char* kLightTypeNames[] = {"directional", "headlight"};
constexpr const auto& enum_names(LightType) { return kLightTypeNames; }

struct Light {
  LightType type = LightType::Directional;
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // world, towards the light (directional only)
  glm::vec3 color{1.0f};                  // linear RGB
  float intensity = 1.0f;
};

// One of the drop-off influences of Singh's exploratory cameras: intensity * (1 - clamp(d/R))^k.
struct Dropoff {
  bool enabled = false;
  float intensity = 1.0f;  // >= 0
  float radius = 1.0f;     // > 0; world units (positional) or frustum half-widths (directional, 1 = the edge)
  float decay = 1.0f;      // > 0
};

// Singh's painted influence: intensity * the vertex's painted value for the camera, taken from
// a per-vertex scalar of the meshes ("attribute") or a weights file ("file": one value per vertex
// of all meshes in scene order, as loaded, before subdivision).
struct Painted {
  bool enabled = false;
  float intensity = 1.0f;  // >= 0
  std::string attribute;   // a mesh's VertexScalar name (meshes without it paint 0)
  std::string file;        // resolved path; exactly one of attribute and file
};

// An exploratory camera of Singh's non-linear perspective: a linear camera, its viewport, and
// the influences that weigh it at each point (DESIGN.md, "Singh blend"; docs/CONVENTIONS.md).
struct ExploratoryCamera {
  LinearCamera camera;
  Viewport viewport;
  float base = 0.0f;    // constant raw weight, >= 0
  Dropoff positional;   // around the camera's center of interest
  Dropoff directional;  // from the view axis to the frustum's edge
  Painted painted;      // per-vertex values painted for this camera
};

// A widget's source volume (the widgets paper, section 9; DESIGN.md, "Widgets"): a sphere with
// the fall-off of eq. 3 between r_in and r_out, or an oriented box with a fall-off width.
struct WidgetVolume {
  bool box = false;
  glm::vec3 center{0.0f};           // world
  float r_in = 0.5f, r_out = 1.0f;  // sphere: world units, 0 <= r_in < r_out
  glm::vec3 half_size{0.5f};        // box: half extents along its axes, world units, > 0
  glm::mat3 axes{1.0f};             // box: columns = its unit axes in world space ("rotate")
  float falloff = 0.0f;             // box: fall-off width outside it, world units (0 = hard edge)
};

// One widget of the widgets paper: its volume, its local camera's parameters, its destination
// (where its volume appears on screen) and its relations to other widgets.
struct Widget {
  WidgetKind type = WidgetKind::Unwrap;
  std::string id;  // unique
  WidgetVolume volume;
  bool has_normal = false;             // unwrap: the surface normal at the center, given...
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // ...or taken from the mesh near the center (world, unit; docs/CONVENTIONS.md)
  float magnification = 2.0f;          // fisheye: m > 0
  bool auto_destination = true;        // "destination": "auto" (sections 6.2, 7.1) or {center, scale}
  glm::vec2 destination_center{0.0f};  // canonical screen space: where the volume's center lands
  float destination_scale = 1.0f;      // times the local camera's zoom, > 0
  int parent = -1;  // index into widgets ("parent": id): its local camera is this one's default camera
  int chain = -1;   // index into widgets ("chain": id of the previous widget of the chain)
};

// "destination_frames": each widget's destination area outlined in the colour image and the
// `project` SVG, as the paper's figures draw them (the red boxes of Figs. 3 and 6).
struct DestinationFrames {
  bool enabled = false;             // the key is present
  glm::vec3 color{1.0f, 0.0f, 0.0f};  // linear RGB
  float width = 2.0f;               // line width in pixels, centred on the box's outline, (0, 64]
};

// The widgets paper's keyframe panorama (section 11): keyframe cameras in order, each drawing the
// vertices nearest its region of interest, blended with its neighbours (eq. 5).
struct PanoramaSettings {
  std::vector<LinearCamera> keyframes;  // 2..16, in order ("keyframes", or "path" sampled)
  bool occlusion = false;               // the occlusion check (Fig. 15)
  bool paper_blend = false;             // "blend": "paper" (eq. 5 as printed) | "continuous"
  float r_out = 0.0f;                   // world units; 0 = half the distance between neighbouring centers
  float r_in = 0.0f;                    // world units; 0 = half of r_out
  std::vector<glm::vec2> destinations;  // canonical screen, one per keyframe; empty = from the average camera
};

enum class BlendMode { Camera, Points };
inline constexpr const char* kBlendModeNames[] = {"camera", "points"};
constexpr const auto& enum_names(BlendMode) { return kBlendModeNames; }
// How Singh scenes are lit: normals in world space seen from the master (the widgets paper), or
// each vertex's local frame as its blended camera sees it (Singh's choice).
enum class SinghLighting { World, Blended };
inline constexpr const char* kSinghLightingNames[] = {"world", "blended"};
constexpr const auto& enum_names(SinghLighting) { return kSinghLightingNames; }

struct Scene {
  std::string file;  // the scene file as given, for messages
  OutputSettings output;
  // Which of the sections below the scene draws with, set once by the loader (projection_mode.h);
  // the other sections stay empty.
  ProjectionMode mode = ProjectionMode::Linear;
  LinearCamera camera;                     // the linear camera; with "cameras", the master one
  std::vector<ExploratoryCamera> cameras;  // Singh's cameras (mode Singh)
  int master = 0;                          // index into cameras
  BlendMode blend = BlendMode::Camera;     // Singh's interpolated camera, or blended points
  SinghLighting lighting = SinghLighting::World;
  std::vector<Widget> widgets;  // the widgets paper's widgets over `camera`, the default camera (mode Widgets)
  DestinationFrames destination_frames;  // widget scenes: outlines of the destination areas
  PanoramaSettings panorama;    // keyframe cameras instead of `camera` (mode Panorama)
  AugmentedScene augmented;     // a panorama with object movies, no meshes (mode Augmented)
  std::vector<MeshItem> meshes;
  std::vector<Light> lights;  // absent in the file: one headlight
  glm::vec3 ambient{0.08f};   // linear RGB
  std::string hash;           // 16 hex digits of the scene's JSON text, for metadata and records
};

// Reads and validates a scene file (an animated one at its first frame; scene_source.h has the
// rest). Throws InputError "FILE: /json/pointer: what; expected".
Scene load_scene(const std::filesystem::path& path);
// Validates an already parsed document; `file` names it in messages, `base_dir` resolves paths.
// `output_option` (-o), when given, is the output path instead of /output/path: its extension
// decides the format, and the scene's other output settings are checked against that format.
Scene parse_scene(const nlohmann::json& document, const std::string& file, const std::filesystem::path& base_dir,
                  const std::string& output_option = "");

// Checks the output settings' path and format agree; used again after a -o override.
void check_output_path(OutputSettings& output, bool format_given, const std::string& file, const std::string& pointer);

}  // namespace pv
