// polyview render: a scene's meshes loaded once, one GL context and renderer, and a frame rendered
// and written on request. The pieces the CLI's render, project and the benchmarks share.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "gpu/context.h"
#include "gpu/mesh_renderer.h"
#include "image/image.h"
#include "image/image_io.h"
#include "mesh/mesh.h"
#include "render/frame_renderer.h"
#include "render/scene_camera.h"
#include "render/scene_projection.h"
#include "scene/scene.h"

namespace pv {

// Every mesh of the scene (file or procedural), in scene order. Throws InputError naming the
// mesh's JSON pointer when its file is bad.
std::vector<Mesh> load_scene_meshes(const Scene& scene);

// The lights of the scene in world space (a headlight points from the scene towards the eye).
FrameLighting scene_lighting(const Scene& scene);

class SceneRenderer : public FrameRenderer {
 public:
  // Makes the context and programs and draws one small warm-up frame at the scene's size, so
  // llvmpipe compiles its shaders and allocates the framebuffer while meshes are still loading.
  SceneRenderer(const Scene& scene, std::unique_ptr<GlContext> context);
  SceneRenderer(const Scene& scene, Backend backend) : SceneRenderer(scene, create_gl_context(backend)) {}
  SceneRenderer(const Scene& scene, const std::vector<Mesh>& meshes, Backend backend) : SceneRenderer(scene, backend) {
    upload(meshes);
  }
  // The scene's meshes, in scene order (once).
  void upload(const std::vector<Mesh>& meshes);
  // The next frames' scene: an animated frame or a sweep's value of the scene the renderer was
  // made for, with the same meshes, outputs and camera counts (render/scene_structure.h). The
  // cameras, widget layout and panorama weights follow it; the same scene again costs nothing.
  void set_scene(const Scene& scene) override;
  Image render(int frame) override;
  const Scene& scene() const { return scene_; }
  // The metadata a frame of the current scene is written with (taken before the next set_scene).
  ImageMetadata metadata(int frame) const override;
  // Writes a rendered frame to `path` atomically, with the scene's metadata.
  void write(int frame, const Image& image, const std::filesystem::path& path) const;
  const ContextInfo& context_info() const { return context_->info(); }
  MeshRenderer& mesh_renderer() { return *renderer_; }
  const std::vector<int>& mesh_ids() const { return mesh_ids_; }
  // The current scene's projection set-up (after upload: over the meshes).
  const SceneProjection& projection() const { return projection_; }
  // Widget scenes, after upload: the cameras and destinations (report, warnings).
  const WidgetSetup& widget_setup() const { return projection_.widget; }
  // Panorama scenes, after upload: ROI centers, destinations, weights.
  const PanoramaSetup& panorama_setup() const { return projection_.panorama; }
  // The linear camera frames are lit and written with: the scene's, the default camera after
  // the widgets' layout, or a panorama's average camera.
  PvCamera frame_camera() const { return projection_.camera; }

 private:
  FrameRequest frame_request() const;
  // Hands a projection set-up of scene_ to the GL renderer and keeps it.
  void apply_projection(SceneProjection projection);
  Scene scene_;
  std::vector<Mesh> meshes_;  // kept when the set-up reads them (widget and panorama scenes)
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<MeshRenderer> renderer_;
  std::vector<int> mesh_ids_;
  SceneProjection projection_;
};

}  // namespace pv
