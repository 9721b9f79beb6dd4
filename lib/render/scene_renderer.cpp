#include "render/scene_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <map>

#include "core/error.h"
#include "core/resource_limits.h"
#include "image/image_io.h"
#include "render/destination_frames.h"
#include "render/painted_weights.h"
#include "render/scene_mesh_totals.h"
#include "render/singh_setup.h"

namespace pv {

namespace {

// A mesh after subdivision is held to the mesh_triangles limit, and with `others` (the triangles
// of the scene's other meshes) to scene_triangles: 4^levels grows fast, and a typo must not
// exhaust memory (the default 64M triangles take about 2.3 GB as positions, normals and indices).
void subdivide_as_asked(Mesh& mesh, const MeshItem& item, size_t index, const std::string& scene_file,
                        long long others) {
  if (item.subdivide == 0) return;
  const double triangles = static_cast<double>(mesh.indices.size() / 3) * std::pow(4.0, item.subdivide);
  const std::string where = "/meshes/" + std::to_string(index) + "/subdivide";
  const long long limit = resource_limits().mesh_triangles;
  if (triangles > static_cast<double>(limit))
    throw InputError(scene_file, where,
                     "would make " + std::to_string(static_cast<long long>(triangles)) + " triangles, more than " +
                         limit_text("mesh_triangles", limit) + "; or lower the level");
  const long long scene_limit = resource_limits().scene_triangles;
  if (triangles + static_cast<double>(others) > static_cast<double>(scene_limit))
    throw InputError(scene_file, where,
                     "would make the scene's meshes " + std::to_string(static_cast<long long>(triangles) + others) +
                         " triangles in all, more than " + limit_text("scene_triangles", scene_limit) +
                         "; or lower the level");
  mesh = subdivide_uniform(mesh, item.subdivide);
}

// Object space -> pixels under the scene's projection, for adaptive subdivision; NaN behind the
// camera. Painted values are left out: the bend is measured with the influences that vary with position.
std::function<glm::vec2(const glm::vec3&)> pixel_projection(const Scene& scene, const glm::mat4& model) {
  const PvCamera camera = scene_gpu_camera(scene);
  const PvSingh singh = singh_uniforms(scene);
  const glm::vec2 size(scene.output.width, scene.output.height);
  return [=](const glm::vec3& p) {
    const glm::vec3 world(model * glm::vec4(p, 1.0f));
    const glm::vec4 clip = singh.setup.x == 0 ? glsl::pv_clip_from_world(camera, world)
                                              : glsl::pv_singh_clip(singh, world, glsl::pv_zero_weights());
    if (!(clip.w > 0.0f)) return glm::vec2(std::nanf(""));
    const glm::vec3 s = glsl::pv_screen_from_clip(clip);
    return glm::vec2(0.5f * (s.x + 1.0f) * size.x, 0.5f * (1.0f - s.y) * size.y);
  };
}

}  // namespace

std::vector<Mesh> load_scene_meshes(const Scene& scene) {
  // The scene-wide limits: first what the scene claims, before a file is read; then as loaded.
  const std::map<std::string, Mesh> built_in = make_built_in_meshes(scene);
  check_mesh_totals(claimed_mesh_totals(scene, built_in), scene, "/meshes",
                    "(built-in ones counted, files by their size, before any is read)");
  MeshTotals loaded;
  std::vector<Mesh> meshes;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshItem& item = scene.meshes[i];
    const std::string where = "/meshes/" + std::to_string(i);
    if (!item.procedural.empty()) {
      meshes.push_back(built_in.at(item.procedural));
    } else {
      try {
        meshes.push_back(load_mesh_file(item.file, {item.crease_angle}));
      } catch (const InputError& e) {
        // Say which scene entry pulled the file in, as well as what is wrong with the file.
        throw with_context(e, "mesh " + where + " of " + scene.file);
      }
    }
    add_mesh(loaded, meshes.back());
    check_mesh_totals(loaded, scene, where, "up to this one");
  }
  // Weights files count the vertices as loaded, so they attach before any subdivision.
  attach_painted_files(scene, meshes);
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshItem& item = scene.meshes[i];
    if (item.subdivide == 0 && item.adaptive_tolerance <= 0.0f) continue;
    MeshTotals before;
    add_mesh(before, meshes[i]);
    subdivide_as_asked(meshes[i], item, i, scene.file, loaded.triangles - before.triangles);
    if (item.adaptive_tolerance > 0.0f)
      meshes[i] = subdivide_adaptive(meshes[i], pixel_projection(scene, item.transform), item.adaptive_tolerance,
                                     item.adaptive_max_levels, static_cast<size_t>(resource_limits().mesh_triangles));
    MeshTotals after;
    add_mesh(after, meshes[i]);
    loaded.vertices += after.vertices - before.vertices;
    loaded.triangles += after.triangles - before.triangles;
    check_mesh_totals(loaded, scene, "/meshes/" + std::to_string(i), "subdivided up to this one");
  }
  check_painted_values(scene, meshes);
  return meshes;
}

FrameLighting scene_lighting(const Scene& scene) {
  FrameLighting lighting;
  lighting.ambient = scene.ambient;
  const glm::vec3 to_eye = glm::normalize(scene.camera.eye - scene.camera.center);
  for (const Light& light : scene.lights) {
    DirectionalLight l;
    l.direction = light.type == LightType::Headlight ? to_eye : glm::normalize(light.direction);
    l.radiance = light.color * light.intensity;
    lighting.lights.push_back(l);
  }
  return lighting;
}

SceneRenderer::SceneRenderer(const Scene& scene, std::unique_ptr<GlContext> context)
    : scene_(scene), context_(std::move(context)) {
  renderer_ = std::make_unique<MeshRenderer>(*context_);
  apply_projection(scene_projection(scene_, nullptr));  // the programs only: the cameras come with the meshes
  Mesh box_mesh = make_box();
  const int box = renderer_->upload(box_mesh, painted_values(scene_, box_mesh));
  const glm::mat4 tiny = glm::scale(glm::mat4(1.0f), glm::vec3(1e-3f));
  renderer_->render(scene_gpu_camera(scene_), scene_lighting(scene_), {{box, tiny, glm::vec3(0.5f)}}, frame_request());
}

void SceneRenderer::upload(const std::vector<Mesh>& meshes) {
  // Painted values are Singh's; a panorama's keyframe weights replace them in apply_projection.
  for (const Mesh& mesh : meshes) mesh_ids_.push_back(renderer_->upload(mesh, painted_values(scene_, mesh)));
  apply_projection(scene_projection(scene_, &meshes));
  if (projection_.keeps_meshes) meshes_ = meshes;
}

void SceneRenderer::set_scene(const Scene& scene) {
  if (scene.hash == scene_.hash) return;
  scene_ = scene;
  apply_projection(scene_projection(scene_, &meshes_));
}

void SceneRenderer::apply_projection(SceneProjection projection) {
  projection_ = std::move(projection);
  const std::vector<std::vector<PvWeights>>& keyframe_weights = projection_.panorama.weights;
  for (size_t m = 0; m < keyframe_weights.size(); ++m) renderer_->set_painted(mesh_ids_[m], keyframe_weights[m]);
  renderer_->set_singh(projection_.singh, {projection_.painted, scene_.lighting == SinghLighting::Blended});
  if (projection_.widgets) renderer_->set_widgets(projection_.widget.widgets);
}

FrameRequest SceneRenderer::frame_request() const {
  const OutputSettings& o = scene_.output;
  FrameRequest request;
  request.target = {o.width, o.height, std::min(o.samples, std::max(1, context_->info().max_samples)),
                    o.format == ImageFormat::Exr && o.bit_depth == 32};
  request.background = glm::vec4(glm::vec3(o.background) * o.background.a, o.background.a);  // premultiplied
  request.read_depth = o.format == ImageFormat::Exr;
  request.singh_weights = o.aov_weights;
  request.singh_dominant = o.aov_dominant;
  return request;
}

Image SceneRenderer::render(int /*frame*/) {  // the frame's values come with set_scene
  std::vector<DrawItem> items;
  for (size_t i = 0; i < scene_.meshes.size(); ++i)
    items.push_back(
        {mesh_ids_[i], scene_.meshes[i].transform, scene_.meshes[i].color, scene_.meshes[i].cull_back_faces});
  Image image = renderer_->render(frame_camera(), scene_lighting(scene_), items, frame_request());
  // Drawn over the model into the colour only: depth and the AOVs stay the model's.
  if (scene_.destination_frames.enabled && projection_.widgets)
    draw_destination_frames(image, destination_frame_boxes(projection_.widget.layout), scene_.destination_frames);
  return image;
}

void SceneRenderer::write(int frame, const Image& image, const std::filesystem::path& path) const {
  write_image(image, path, scene_.output.format, scene_.output.bit_depth, metadata(frame));
}

ImageMetadata SceneRenderer::metadata(int frame) const {
  ImageMetadata metadata;
  metadata.scene_hash = scene_.hash;
  metadata.world_to_camera = world_to_camera_matrix(scene_.camera);
  metadata.world_to_ndc = world_to_ndc_matrix(frame_camera());
  metadata.extra = {
      {"frame", std::to_string(frame)}, {"backend", context_->info().backend}, {"renderer", context_->info().renderer}};
  metadata.extra.insert(metadata.extra.end(), projection_.reports.begin(), projection_.reports.end());
  return metadata;
}

}  // namespace pv
