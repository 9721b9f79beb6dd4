// polyview bench: t-DBVM novel views against ground truth (issue 7). Captures
// an object movie of a mesh with polyview's renderer, then for random
// directions inside the captured range compares the morph (eq. 4, from `om
// prepare`'s depth maps, with and without the anchor term), the morph from the
// renderer's true depths (what the depth maps cost), the nearest captured view
// and a cross-dissolve of the triangle's three views by the same weights
// against the renderer's image from that direction: PSNR and SSIM over the
// union of the masks. The morphs de-rectify with the exact rotation (the camera
// looks at the object's center, as the truth's does); the paper's blended
// rotation is scored against the truth rendered with its own camera.
//   bench_tdbvm quality SOURCE STEP WxH DIRECTIONS SEED [EXAMPLES_DIR]
//   bench_tdbvm speed SOURCE STEP WxH RUNS
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "ibr/capture_object_movie.h"
#include "ibr/novel_views.h"
#include "eval/true_depth.h"
#include "eval/view_error.h"
#include "ibr/view_renderer.h"
#include "eval/view_ssim.h"
#include "image/image_io.h"
#include "image/image_read.h"
#include "image/oiio_module.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

pv::CaptureSettings settings_for(const std::string& source, double step, const std::string& size, const fs::path& out) {
  pv::CaptureSettings s;
  s.source = source;
  s.pan = {0.0, 360.0 - step, step};
  s.tilt = {0.0, 60.0, step};
  if (std::sscanf(size.c_str(), "%dx%d", &s.width, &s.height) != 2) throw pv::InputError("", "size", "expected WxH");
  s.output = out;
  return s;
}

fs::path work_folder() {
  const fs::path dir = fs::temp_directory_path() / ("polyview_bench_tdbvm_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A cross-dissolve: the three views' images blended by the weights
// (premultiplied).
pv::Image cross_dissolve(const std::array<const pv::Image*, 3>& images, const std::array<double, 3>& w) {
  pv::Image out = *images[0];
  for (size_t i = 0; i < out.rgba.size(); ++i)
    out.rgba[i] = float(w[0] * images[0]->rgba[i] + w[1] * images[1]->rgba[i] + w[2] * images[2]->rgba[i]);
  out.depth.clear();
  return out;
}

struct Scores {
  std::vector<double> psnr, ssim;
  void add(const pv::Image& estimate, const pv::Image& truth) {
    psnr.push_back(pv::compare_views(estimate, truth).psnr);
    ssim.push_back(pv::view_ssim(estimate, truth));
  }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / double(v.size());
  }
};

// truth | estimate | nearest, side by side.
void write_triple(const pv::Image& a, const pv::Image& b, const pv::Image& c, const fs::path& path) {
  pv::Image out;
  out.width = a.width * 3;
  out.height = a.height;
  out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 0.0f);
  const std::array<const pv::Image*, 3> parts{&a, &b, &c};
  for (int k = 0; k < 3; ++k)
    for (int y = 0; y < a.height; ++y)
      std::copy_n(&parts[k]->rgba[size_t(y) * size_t(a.width) * 4], size_t(a.width) * 4,
                  &out.rgba[(size_t(y) * size_t(out.width) + size_t(k) * size_t(a.width)) * 4]);
  for (size_t i = 0; i < out.rgba.size(); i += 4)  // over white, as the docs show them
    for (int ch = 0; ch < 3; ++ch) out.rgba[i + ch] += 1.0f - out.rgba[i + 3];
  for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 1.0f;
  pv::write_image(out, path, pv::ImageFormat::Png, 8, {});
}

int quality(const std::string& source, double step, const std::string& size, int count, unsigned seed,
            const std::string& examples) {
  const fs::path work = work_folder();
  const pv::CaptureSettings s = settings_for(source, step, size, work / "om");
  auto t0 = Clock::now();
  pv::capture_object_movie(s, pv::Backend::Auto);
  fs::create_directories(work / "om_no_anchors");
  for (const auto& e : fs::directory_iterator(work / "om"))
    fs::copy(e.path(), work / "om_no_anchors" / e.path().filename());
  const pv::ObjectMovie om = pv::load_object_movie(work / "om");
  std::printf(
      "== %s, %g-degree steps (pan 0..%g, tilt 0..60), %s, %zu views, "
      "captured in %.1f s\n",
      source.c_str(), step, 360.0 - step, size.c_str(), om.views.size(), seconds_since(t0));
  pv::ViewRenderer truth(s, pv::Backend::Auto);
  pv::NovelViewOptions with, without;
  with.morph.rotation = without.morph.rotation = pv::MorphRotation::Exact;
  without.prepare.depth.matching.anchors = false;
  pv::NovelViews views(om, with, {}), plain(pv::load_object_movie(work / "om_no_anchors"), without, {});
  const pv::ViewTriangulation& t = views.triangulation();
  std::vector<pv::Image> originals;
  for (const pv::OmView& v : om.views) originals.push_back(pv::read_image(om.folder / v.image));
  std::map<int, pv::PreparedTriangle> true_triangles;
  std::vector<pv::Image> with_depth(om.views.size());

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pan(0.0, 360.0), sin_tilt(0.0, std::sin(glm::radians(60.0)));
  Scores morph, morph_plain, morph_true, morph_blended, nearest, dissolve;
  double morph_seconds = 0.0;
  int improved = 0;
  t0 = Clock::now();
  for (int n = 0; n < count;) {
    const pv::PanTilt d{pan(rng), glm::degrees(std::asin(sin_tilt(rng)))};
    const auto hit = pv::find_triangle(t, pv::pan_tilt_direction(d.pan, d.tilt));
    if (!hit) continue;  // under the top row's great-circle arcs
    ++n;
    const pv::Image expected = truth.render(d);
    const auto m0 = Clock::now();
    const pv::Image m = views.view(d.pan, d.tilt);
    morph_seconds += seconds_since(m0);
    const pv::Image mp = plain.view(d.pan, d.tilt);
    const pv::ViewTriangle& tri = t.triangles[size_t(hit->triangle)];
    // The nearest captured view, and the cross-dissolve of the three.
    const glm::dvec3 dir = pv::pan_tilt_direction(d.pan, d.tilt);
    size_t best = 0;
    for (size_t v = 0; v < om.views.size(); ++v)
      if (glm::dot(t.directions[v], dir) > glm::dot(t.directions[best], dir)) best = v;
    const pv::Image cd = cross_dissolve(
        {&originals[size_t(tri.views[0])], &originals[size_t(tri.views[1])], &originals[size_t(tri.views[2])]},
        hit->weights);
    // The morph from true depths.
    auto it = true_triangles.find(hit->triangle);
    if (it == true_triangles.end()) {
      for (int v : tri.views)
        if (with_depth[size_t(v)].rgba.empty())
          with_depth[size_t(v)] = truth.render({om.views[size_t(v)].pan, om.views[size_t(v)].tilt});
      it = true_triangles.emplace(hit->triangle, pv::prepare_true_triangle(om, t, hit->triangle, with_depth)).first;
    }
    const std::array<double, 3> w = pv::weights_in_rectification_order(tri, it->second.rectification, *hit);
    const pv::Intrinsics& out = om.views[size_t(it->second.rectification.views[0])].intrinsics;
    const pv::Image mt = pv::morph_view(it->second, w, out, with.morph);
    // The paper's blended rotation, against the truth from its camera.
    pv::MorphOptions blended;
    blended.rotation = pv::MorphRotation::Blended;
    const pv::NovelCamera camera = pv::novel_camera(it->second.rectification, w, out, blended);
    const pv::PreparedTriangle& prepared = views.prepared(hit->triangle);
    morph_blended.add(pv::morph_view(prepared, w, out, blended),
                      truth.render(camera.center / camera.scale, camera.rotation));
    morph.add(m, expected);
    morph_plain.add(mp, expected);
    morph_true.add(mt, expected);
    nearest.add(originals[best], expected);
    dissolve.add(cd, expected);
    improved += morph.psnr.back() > nearest.psnr.back();
    if (!examples.empty() && n <= 3) {
      char name[96];
      std::snprintf(name, sizeof(name), "tdbvm_%s_%g_%d.png", fs::path(source).stem().stem().string().c_str(), step, n);
      write_triple(expected, m, originals[best], fs::path(examples) / name);
      std::printf(
          "example %d: pan %.1f tilt %.1f -> %s (truth | morph | "
          "nearest view)\n",
          n, d.pan, d.tilt, (fs::path(examples) / name).c_str());
    }
  }
  std::printf("%d directions in %.1f s (%d triangles prepared on the way)\n", count, seconds_since(t0),
              views.triangles_computed() + plain.triangles_computed());
  auto row = [&](const char* name, const Scores& sc) {
    std::printf(
        "%-34s PSNR %6.2f dB (%+5.2f vs nearest, %+5.2f vs dissolve)  "
        "SSIM %.4f\n",
        name, Scores::mean(sc.psnr), Scores::mean(sc.psnr) - Scores::mean(nearest.psnr),
        Scores::mean(sc.psnr) - Scores::mean(dissolve.psnr), Scores::mean(sc.ssim));
  };
  row("morph (prepared depth, anchors)", morph);
  row("  the same, blended rotation (*)", morph_blended);
  row("morph (prepared depth, no anchors)", morph_plain);
  row("morph (true depth)", morph_true);
  row("cross-dissolve of the three views", dissolve);
  row("nearest captured view", nearest);
  std::printf("(*) against the truth rendered from the blended camera\n");
  std::printf(
      "morph beats the nearest view in %d of %d directions; mean morph "
      "time %.1f ms (triangle loads included)\n",
      improved, count, 1e3 * morph_seconds / count);
  fs::remove_all(work);
  return 0;
}

int speed(const std::string& source, double step, const std::string& size, int runs) {
  const fs::path work = work_folder();
  pv::capture_object_movie(settings_for(source, step, size, work / "om"), pv::Backend::Auto);
  const pv::ObjectMovie om = pv::load_object_movie(work / "om");
  const pv::ViewTriangulation t = pv::triangulate_views(om);
  std::printf("== %s, %g-degree steps, %s, %zu views, %zu triangles\n", source.c_str(), step, size.c_str(),
              om.views.size(), t.triangles.size());
  pv::PrepareOptions prepare;
  const auto t0 = Clock::now();
  const pv::PrepareSummary summary = pv::prepare_object_movie(om, t, prepare, {}, {});
  std::printf(
      "prepare: %d triangles in %.2f s: %.3f s per triangle (depth "
      "%.3f s per triangle)\n",
      summary.triangles, seconds_since(t0), seconds_since(t0) / summary.triangles,
      summary.compute_seconds / summary.computed);
  const pv::PreparedTriangle p = pv::load_prepared_triangle(om, t, 0, prepare, {});
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto m0 = Clock::now();
    const pv::Image image = pv::morph_view(p, {0.4, 0.35, 0.25}, om.views[size_t(p.rectification.views[0])].intrinsics);
    ms.push_back(1e3 * seconds_since(m0));
    if (image.rgba.empty()) return 1;
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "morph from prepared data in memory: median %.2f ms, min %.2f ms "
      "over %d runs\n",
      ms[ms.size() / 2], ms[0], runs);
  const auto l0 = Clock::now();
  for (int i = 0; i < 5; ++i) pv::load_prepared_triangle(om, t, i % summary.triangles, prepare, {});
  std::printf(
      "loading a prepared triangle (3 views read and rectified, depth "
      "EXR read): %.1f ms\n",
      1e3 * seconds_since(l0) / 5);
  fs::remove_all(work);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    pv::preload_image_module();
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "quality" && argc >= 7)
      return quality(argv[2], std::stod(argv[3]), argv[4], std::stoi(argv[5]), unsigned(std::stoul(argv[6])),
                     argc > 7 ? argv[7] : "");
    if (mode == "speed" && argc >= 6) return speed(argv[2], std::stod(argv[3]), argv[4], std::stoi(argv[5]));
    std::fprintf(stderr,
                 "usage: bench_tdbvm quality SOURCE STEP WxH "
                 "DIRECTIONS SEED [EXAMPLES_DIR]\n"
                 "       bench_tdbvm speed SOURCE STEP WxH RUNS\n");
    return 2;
  } catch (const pv::InputError& e) {  // a missing or bad mesh: bad input, as polyview says it
    std::fprintf(stderr, "bench_tdbvm: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tdbvm: %s\n", e.what());
    return 1;
  }
}
