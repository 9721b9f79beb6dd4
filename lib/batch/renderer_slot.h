// polyview batch: the renderer a run keeps. Made for a base scene, it serves every later scene
// with the same structure (render/scene_structure.h) and the same input files (path, size and
// modification time), so their meshes load and upload once; another scene replaces it.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <vector>

#include "gpu/context.h"
#include "mesh/mesh.h"
#include "render/frame_renderer.h"
#include "scene/scene.h"

namespace pv {

// Where a new renderer's GL context comes from: a new one per renderer (the CLI), or one context
// lent to every renderer in turn (the Python module's Renderer, gpu/context.h borrow_gl_context).
using GlContextSource = std::function<std::unique_ptr<GlContext>()>;

// Where a new renderer's meshes come from: load_scene_meshes (the CLI), or a cache that keeps
// the last scene's meshes across renderers (the Python module, python/src/mesh_cache.h).
using MeshSource = std::function<std::vector<Mesh>(const Scene&)>;

// "path size mtime" lines of the files a renderer reads for `base` (meshes, painted weights, an
// augmented panorama and its close-ups): a file rewritten between two renders is read again.
std::string input_file_stamps(const Scene& base);

// Seconds spent making renderers: GL set-up with its warm-up frame; the rest of mesh loading and upload.
struct RendererSetupTimes {
  double setup_s = 0.0, load_s = 0.0;
  int made = 0;  // renderers made (the others were reused)
};

// What a renderer is made for: the structure, the stamps of the files it loads, plus the whole
// base scene when a mesh adapts its subdivision to the camera (then the meshes differ per camera).
std::string renderer_key(const Scene& base);

class RendererSlot {
 public:
  // `log_setup`: a new renderer's widget layout or panorama set-up goes to the log (stderr).
  RendererSlot(GlContextSource contexts, bool log_setup, MeshSource meshes = load_meshes)
      : contexts_(std::move(contexts)), meshes_(std::move(meshes)), log_setup_(log_setup) {}
  // The renderer for `base`: the current one when its key matches, else a new one, made after
  // `before_replace` has run (a batch finishes the old renderer's frames first). Throws
  // InputError for a bad mesh or panorama file, RuntimeFailure when GL cannot be set up.
  FrameRenderer& renderer_for(Scene base, RendererSetupTimes& times, const std::function<void()>& before_replace = {});
  FrameRenderer* current() { return renderer_.get(); }
  // Drops the renderer (and its GL objects; a lent context stays with its owner).
  void reset();

 private:
  static std::vector<Mesh> load_meshes(const Scene& scene);  // load_scene_meshes
  GlContextSource contexts_;
  MeshSource meshes_;
  bool log_setup_ = true;
  std::string key_;
  Scene base_;  // the scene the renderer was made for (its lifetime covers the renderer's)
  std::unique_ptr<FrameRenderer> renderer_;
};

}  // namespace pv
