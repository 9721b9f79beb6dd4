#include "batch/renderer_slot.h"

#include <chrono>
#include <filesystem>
#include <future>

#include "augment/augmented_renderer.h"
#include "core/event_log.h"
#include "image/oiio_module.h"
#include "render/scene_renderer.h"
#include "render/scene_structure.h"

namespace pv {
namespace {

double seconds_since(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last).count();
  last = now;
  return seconds;
}

// "path size mtime" of an input file, so that a file rewritten between two renders is read
// again; a missing file stamps as such (loading it reports the error).
std::string file_stamp(const std::string& path) {
  if (path.empty()) return "";
  std::error_code ec;
  const auto size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
  const auto time = std::filesystem::last_write_time(path, ec);
  if (ec) return path + " missing\n";
  return path + ' ' + std::to_string(size) + ' ' + std::to_string(time.time_since_epoch().count()) + '\n';
}

}  // namespace

std::string input_file_stamps(const Scene& base) {
  std::string stamps;
  for (const MeshItem& m : base.meshes) stamps += file_stamp(m.file);
  for (const ExploratoryCamera& c : base.cameras) stamps += file_stamp(c.painted.file);
  const AugmentedScene& a = base.augmented;
  stamps += file_stamp(a.panorama);
  for (const CloseUpSpec& c : a.close_ups) stamps += file_stamp(c.image);
  return stamps;
}

std::string renderer_key(const Scene& base) {
  std::string key = scene_structure(base) + input_file_stamps(base);
  for (const MeshItem& m : base.meshes)
    if (m.adaptive_tolerance > 0.0f) return key + base.hash;
  return key;
}

std::vector<Mesh> RendererSlot::load_meshes(const Scene& scene) { return load_scene_meshes(scene); }

void RendererSlot::reset() {
  renderer_.reset();
  key_.clear();
}

FrameRenderer& RendererSlot::renderer_for(Scene base, RendererSetupTimes& times,
                                          const std::function<void()>& before_replace) {
  const std::string key = renderer_key(base);
  if (renderer_ && key == key_) return *renderer_;
  if (before_replace) before_replace();
  auto clock = std::chrono::steady_clock::now();
  reset();
  ++times.made;
  base_ = std::move(base);
  if (base_.mode == ProjectionMode::Augmented) {  // a panorama and object movies: no meshes
    renderer_ = std::make_unique<AugmentedRenderer>(base_, contexts_());
    preload_image_module();
    times.setup_s += seconds_since(clock);
    key_ = key;
    return *renderer_;
  }
  // Meshes load on a second thread while this one starts GL (context, shaders, warm-up frame).
  auto meshes = std::async(std::launch::async, [this] { return meshes_(base_); });
  auto mesh_renderer = std::make_unique<SceneRenderer>(base_, contexts_());
  // OpenImageIO loads while the first frame renders: started earlier, its dlopen holds the loader
  // lock Mesa's driver loading needs (docs/BENCHMARKS.md).
  preload_image_module();
  times.setup_s += seconds_since(clock);
  mesh_renderer->upload(meshes.get());
  times.load_s += seconds_since(clock);
  if (log_setup_) {  // the adjusted default camera and every destination, to the log
    for (const auto& [name, report] : mesh_renderer->projection().reports) log_note(name, report);
    for (const std::string& warning : mesh_renderer->widget_setup().layout.warnings) log_note("warning", warning);
  }
  renderer_ = std::move(mesh_renderer);
  key_ = key;
  return *renderer_;
}

}  // namespace pv
