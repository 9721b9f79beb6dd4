#include "renderer_core.h"

#include "core/error.h"
#include "render/scene_renderer.h"

namespace pv::python {
namespace {

// The output the CLI's float EXR is rendered with (its format decides the render target:
// float colour and depth), with the AOVs asked for. Frames are not written: the path stays.
void as_float_exr(Scene& scene, const RenderRequest& r) {
  const bool blends = scene.mode == ProjectionMode::Singh || scene.mode == ProjectionMode::Widgets;
  if ((r.weights || r.dominant) && !blends)
    throw InputError(scene.file, "aovs",
                     std::string("asks for \"") + (r.weights ? "weights" : "dominant") +
                         "\", which needs \"cameras\" or \"widgets\" in the scene; expected only \"Z\" here");
  scene.output.format = ImageFormat::Exr;
  scene.output.bit_depth = 32;
  scene.output.aov_weights = r.weights;
  scene.output.aov_dominant = r.dominant;
}

}  // namespace

RendererCore::RendererCore(Backend backend) {
  context_ = worker_.run([backend] { return create_gl_context(backend); });
  slot_ = std::make_unique<RendererSlot>([this] { return borrow_gl_context(*context_); }, false,
                                         [this](const Scene& scene) { return meshes_.meshes_for(scene); });
}

RendererCore::~RendererCore() {
  worker_.run([this] {
    slot_.reset();
    context_.reset();
  });
}

Image RendererCore::render(const RenderRequest& request) {
  // Read and validated on the calling thread (the GIL is released): only GL work waits for the GL thread.
  const SceneSource source = load_scene_input(request.scene, request.overrides);
  Scene base = frame_scene(source, source.animation.start);
  Scene scene = frame_scene(source, request.frame);
  as_float_exr(base, request);
  as_float_exr(scene, request);
  return worker_.run([&] {
    RendererSetupTimes times;
    FrameRenderer& renderer = slot_->renderer_for(std::move(base), times);
    stats_.renderers_made += times.made;
    stats_.setup_s += times.setup_s;
    stats_.load_s += times.load_s;
    renderer.set_scene(scene);
    return renderer.render(request.frame);
  });
}

VertexTable RendererCore::project(const SceneInput& input, int frame, const std::vector<std::string>& overrides) {
  const SceneSource source = load_scene_input(input, overrides);
  const Scene scene = frame_scene(source, frame);
  return projected_vertex_table(scene, meshes_.meshes_for(scene));
}

RendererStats RendererCore::stats() const {
  RendererStats s = stats_;
  s.meshes_loaded = meshes_.loads();
  return s;
}

}  // namespace pv::python
