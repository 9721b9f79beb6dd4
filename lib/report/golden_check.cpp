// Checking one golden case in-process: render, compare with the reference, display images.
#include <chrono>
#include <future>

#include "core/error.h"
#include "image/image_io.h"
#include "render/scene_renderer.h"
#include "report/golden_cases.h"

namespace pv {
namespace {

// Renders the scene's frame 0 to `path` (its extension picks the format, as `render -o` does).
void render_case(const GoldenCase& c, const std::filesystem::path& path, Backend backend) {
  Scene scene = load_scene(c.scene);
  scene.output.path = path.string();
  check_output_path(scene.output, false, c.scene.string(), "/output");
  auto meshes = std::async(std::launch::async, [&scene] { return load_scene_meshes(scene); });
  SceneRenderer renderer(scene, backend);
  renderer.upload(meshes.get());
  renderer.write(0, renderer.render(0), path);
}

// `from` as a PNG at `to` for display: a PNG copied (unless it is `to`), anything else (EXR,
// linear) converted to 8-bit sRGB. Returns `to`, or empty when `from` cannot be shown.
std::filesystem::path display_png(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  if (from.extension() == ".png") {
    if (!std::filesystem::equivalent(from, to, ec))
      std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
    return ec ? std::filesystem::path() : to;
  }
  try {
    write_image(read_image(from), to, ImageFormat::Png, 8, ImageMetadata{});
    return to;
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

GoldenCaseResult check_golden_case(const GoldenCase& c, const CompareThresholds& thresholds,
                                   const std::filesystem::path& out_dir, const std::filesystem::path& report,
                                   Backend backend) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  GoldenCaseResult result;
  result.name = c.name;
  result.thresholds = thresholds;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  const std::string ext = c.reference.extension().string();
  const fs::path rendered = out_dir / ("new" + ext), diff = out_dir / ("diff" + ext);
  fs::remove(rendered, ec);
  fs::remove(diff, ec);
  try {
    render_case(c, rendered, backend);
    result.compare = compare_images(rendered.string(), c.reference.string(), thresholds, diff.string(), 8.0f);
  } catch (const std::exception& e) {  // InputError (scene, mesh) or RuntimeFailure (GL, disk)
    result.error = e.what();
    result.compare.verdict = CompareVerdict::Fail;
  }
  auto shown = [&](const fs::path& from, const char* name) {
    const fs::path png = fs::exists(from) ? display_png(from, out_dir / name) : fs::path();
    return png.empty() ? std::string() : report_relative_path(report, png);
  };
  result.reference_image = shown(c.reference, "reference.png");
  result.new_image = shown(rendered, "new.png");
  result.diff_image = shown(diff, "diff.png");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pv
