#include "batch/run_job.h"

#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <future>
#include <memory>

#include "core/event_log.h"
#include "batch/frame_record.h"
#include "core/file_hash.h"
#include "batch/frame_writer.h"
#include "core/error.h"
#include "core/version.h"
#include "image/image_io.h"
#include "image/oiio_module.h"
#include "augment/augmented_renderer.h"
#include "render/scene_renderer.h"
#include "render/scene_structure.h"

namespace pv {
namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// What a renderer is made for: the structure, plus the whole base scene when a mesh adapts its
// subdivision to the camera (then the meshes differ with every camera).
std::string renderer_key(const Scene& base) {
  std::string key = scene_structure(base);
  for (const MeshItem& m : base.meshes)
    if (m.adaptive_tolerance > 0.0f) return key + base.hash;
  return key;
}

struct ActiveRenderer {
  size_t combo = SIZE_MAX;  // the combination last asked for (its key is then known)
  std::string key;
  Scene base;  // the scene it was made for (its lifetime covers the renderer's)
  std::unique_ptr<FrameRenderer> renderer;
};

double seconds_since(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last).count();
  last = now;
  return seconds;
}

// Makes the renderer for a combination unless the current one serves it. Frames of the same
// combination come in a row, so its base scene is read once, not per frame.
FrameRenderer& renderer_for(const JobPlan& plan, size_t combo, ActiveRenderer& active, const RunOptions& options,
                            FrameWriter& writer, RunResult& result) {
  if (active.renderer && combo == active.combo) return *active.renderer;
  active.combo = combo;
  Scene base = combo_base_scene(plan, combo);
  const std::string key = renderer_key(base);
  if (active.renderer && key == active.key) return *active.renderer;
  writer.finish();  // the old renderer's frames are written before it goes
  auto clock = std::chrono::steady_clock::now();
  active.renderer.reset();
  active.base = std::move(base);
  active.key = key;
  switch (active.base.mode) {
    case ProjectionMode::Augmented:  // a panorama and object movies: no meshes
      active.renderer = std::make_unique<AugmentedRenderer>(active.base, options.backend);
      preload_image_module();
      result.setup_s += seconds_since(clock);
      return *active.renderer;
    case ProjectionMode::Linear:
    case ProjectionMode::Singh:
    case ProjectionMode::Widgets:
    case ProjectionMode::Panorama:  // meshes, drawn by a SceneRenderer below
      break;
  }
  // Meshes load on a second thread while this one starts GL (context, shaders, warm-up frame).
  auto meshes = std::async(std::launch::async, [&active] { return load_scene_meshes(active.base); });
  auto mesh_renderer = std::make_unique<SceneRenderer>(active.base, options.backend);
  SceneRenderer& r = *mesh_renderer;
  active.renderer = std::move(mesh_renderer);
  // OpenImageIO loads while the first frame renders: started earlier, its dlopen holds the loader
  // lock Mesa's driver loading needs (docs/BENCHMARKS.md).
  preload_image_module();
  result.setup_s += seconds_since(clock);
  r.upload(meshes.get());
  result.load_s += seconds_since(clock);
  if (options.log_setup) {  // the adjusted default camera and every destination, to the log
    for (const auto& [name, report] : r.projection().reports) log_note(name, report);
    for (const std::string& warning : r.widget_setup().layout.warnings) log_note("warning", warning);
  }
  return *active.renderer;
}

// A frame rendered, with what writing it needs (copied: the next set_scene changes them).
struct RenderedFrame {
  std::shared_ptr<Image> image;
  ImageMetadata metadata;
  OutputSettings output;
};

RenderedFrame render_item(const JobPlan& plan, const JobItem& item, ActiveRenderer& active, const RunOptions& options,
                          FrameWriter& writer, RunResult& result, ProgressLog& log) {
  try {
    FrameRenderer& renderer = renderer_for(plan, item.combo, active, options, writer, result);
    auto clock = std::chrono::steady_clock::now();
    const Scene scene = item_scene(plan, item);
    renderer.set_scene(scene);
    RenderedFrame frame;
    frame.image = std::make_shared<Image>(renderer.render(item.frame));
    result.render_s += seconds_since(clock);
    frame.metadata = renderer.metadata(item.frame);
    frame.output = scene.output;
    return frame;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    log.frame_failed(item.frame, item.output, e.what());
    throw;
  }
}

// Encodes and writes the image, then its record (so a record always describes finished bytes).
void write_item(const JobItem& item, const RenderedFrame& frame, FrameRecord& record,
                std::chrono::steady_clock::time_point start, RunResult& result) {
  auto clock = std::chrono::steady_clock::now();
  write_image(*frame.image, item.output, frame.output.format, frame.output.bit_depth, frame.metadata);
  record.sha256 = sha256_file(item.output);
  record.bytes = std::filesystem::file_size(item.output);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.written = utc_now();
  write_frame_record(record, item.output);
  result.write_s += seconds_since(clock);  // only this thread writes it until finish()
}

}  // namespace

RunResult run_job(const JobPlan& plan, const std::vector<size_t>& items, const RunOptions& options, ProgressLog& log) {
  RunResult result;
  FrameWriter writer(2);
  ActiveRenderer active;
  log.begin(items.size());
  std::vector<std::string> outputs;
  for (size_t index : items) outputs.push_back(plan.items[index].output);
  remove_stale_temporaries(outputs);  // a killed run's partial files, before anything is written
  for (size_t index : items) {
    const JobItem& item = plan.items[index];
    if (options.skip_existing && check_frame(item.output, item.scene_hash) == FrameState::Complete) {
      log.frame_skipped(item.frame, item.output, "complete");
      ++result.skipped;
      continue;
    }
    log.frame_started(item.frame, item.output);
    const auto start = std::chrono::steady_clock::now();
    const RenderedFrame frame = render_item(plan, item, active, options, writer, result, log);
    FrameRecord record{.polyview = kPolyviewVersion,
                       .scene = plan.scene_file,
                       .scene_hash = item.scene_hash,
                       .frame = item.frame,
                       .sweep = plan.combo_sweep[item.combo],
                       .output = std::filesystem::path(item.output).filename().string()};
    // Rethrows an earlier frame's failed write (which the writer logged).
    writer.submit([=, &log, &result]() mutable {
      try {
        write_item(item, frame, record, start, result);
      } catch (const std::exception& e) {
        log.frame_failed(item.frame, item.output, e.what());
        throw;
      }
      log.frame_written(item.frame, item.output, record.seconds);
      if (options.print_outputs) log_result("output", "file", item.output);
    });
    ++result.rendered;
  }
  writer.finish();
  log.end();
  return result;
}

}  // namespace pv
