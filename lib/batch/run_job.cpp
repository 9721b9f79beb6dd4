#include "batch/run_job.h"

#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <future>

#include "core/event_log.h"
#include "batch/frame_record.h"
#include "core/file_hash.h"
#include "batch/frame_writer.h"
#include "core/error.h"
#include "core/version.h"
#include "image/image_io.h"
#include "batch/renderer_slot.h"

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

double seconds_since(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last).count();
  last = now;
  return seconds;
}

// The run's renderer (batch/renderer_slot.h), and the combination it was last asked for: frames
// of one combination come in a row, so its base scene is read once, not per frame.
struct ActiveRenderer {
  RendererSlot slot;
  size_t combo = SIZE_MAX;
};

FrameRenderer& renderer_for(const JobPlan& plan, size_t combo, ActiveRenderer& active, FrameWriter& writer,
                            RunResult& result) {
  if (active.slot.current() && combo == active.combo) return *active.slot.current();
  active.combo = combo;
  RendererSetupTimes times;
  // The old renderer's frames are written before it goes.
  FrameRenderer& renderer = active.slot.renderer_for(combo_base_scene(plan, combo), times, [&] { writer.finish(); });
  result.setup_s += times.setup_s;
  result.load_s += times.load_s;
  return renderer;
}

// A frame rendered, with what writing it needs (copied: the next set_scene changes them).
struct RenderedFrame {
  std::shared_ptr<Image> image;
  ImageMetadata metadata;
  OutputSettings output;
};

RenderedFrame render_item(const JobPlan& plan, const JobItem& item, ActiveRenderer& active, FrameWriter& writer,
                          RunResult& result, ProgressLog& log) {
  try {
    FrameRenderer& renderer = renderer_for(plan, item.combo, active, writer, result);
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
  ActiveRenderer active{RendererSlot([&options] { return create_gl_context(options.backend); }, options.log_setup),
                        SIZE_MAX};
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
    const RenderedFrame frame = render_item(plan, item, active, writer, result, log);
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
