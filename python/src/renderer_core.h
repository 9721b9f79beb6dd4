// polyview Python module: what polyview.Renderer does, in plain C++ (the binding only converts):
// one GL context on its own thread for the Renderer's life, the batch runner's renderer slot over
// it (a scene's meshes stay uploaded while later scenes share its structure and files), frames
// rendered as the CLI renders a float EXR.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "batch/renderer_slot.h"
#include "gl_worker.h"
#include "image/image.h"
#include "mesh_cache.h"
#include "render/project_vertices.h"
#include "scene_input.h"

namespace pv::python {

struct RenderRequest {
  SceneInput scene;
  int frame = 0;
  std::vector<std::string> overrides;  // "/pointer=JSON", as -D
  bool weights = false;                // Singh's / the widgets' camera weights (singh.w0..)
  bool dominant = false;               // singh.dominant
};

struct RendererStats {
  int renderers_made = 0;  // renderers made: the meshes uploaded (other renders reused one)
  int meshes_loaded = 0;   // mesh sets loaded from their files (others came from the cache)
  double setup_s = 0.0, load_s = 0.0;
};

class RendererCore {
 public:
  // Makes the GL context (RuntimeFailure when there is none).
  explicit RendererCore(Backend backend);
  ~RendererCore();  // GL objects and the context go on the GL thread
  // The frame as `polyview render` writes it to a float EXR: linear premultiplied RGBA, Z, and
  // the AOVs asked for. Throws InputError for bad input.
  Image render(const RenderRequest& request);
  // `polyview project`'s CSV as a table, for the frame's scene.
  VertexTable project(const SceneInput& scene, int frame, const std::vector<std::string>& overrides);
  const ContextInfo& context_info() const { return context_->info(); }
  RendererStats stats() const;

 private:
  GlWorker worker_;
  std::unique_ptr<GlContext> context_;
  MeshCache meshes_;  // shared by render and project
  std::unique_ptr<RendererSlot> slot_;
  RendererStats stats_;
};

}  // namespace pv::python
