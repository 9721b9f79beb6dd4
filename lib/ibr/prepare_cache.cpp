// The t-DBVM cache of `om prepare` (see prepare_cache.h).
#include "ibr/prepare_cache.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_depth.h"
#include "core/file_hash.h"
#include "image/image_io.h"

namespace pv {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCacheFormat = "polyview-tdbvm-cache";
constexpr const char* kDepthChannels[3] = {"tdbvm.s0", "tdbvm.s1", "tdbvm.s2"};

fs::path entry_path(const fs::path& folder, int triangle, const char* extension) {
  char name[40];
  std::snprintf(name, sizeof(name), "triangle_%04d.%s", triangle, extension);
  return folder / name;
}

fs::path& default_root() {  // set_default_cache_root
  static fs::path root;
  return root;
}

// Whether this process may make files in `folder` (or, when it does not exist yet, in the deepest
// folder above it that does). access() also says EROFS for a read-only mount.
bool can_write_in(fs::path folder) {
  std::error_code ec;
  while (!folder.empty() && !fs::exists(folder, ec)) folder = folder.parent_path();
  return ::access(folder.empty() ? "." : folder.c_str(), W_OK | X_OK) == 0;
}

// $XDG_CACHE_HOME/polyview, else ~/.cache/polyview (the XDG base directory rules: a relative
// XDG_CACHE_HOME is ignored).
fs::path user_cache_root() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "polyview";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "polyview";
  throw RuntimeFailure(
      "the object movie's folder cannot be written and there is no per-user cache folder (neither XDG_CACHE_HOME nor "
      "HOME is set); give --cache DIR");
}

// sha256 of the views' images, each read once per run.
class ImageHashes {
 public:
  explicit ImageHashes(const ObjectMovie& om) : om_(om) {}
  const std::string& operator()(int view) {
    auto [it, inserted] = hashes_.try_emplace(view);
    if (inserted) {
      const fs::path path = om_.folder / om_.views[size_t(view)].image;
      it->second = sha256_file(path.string());
      if (it->second.empty())
        throw InputError(path.string(), "", "cannot read the image; expected the view's image file");
    }
    return it->second;
  }

 private:
  const ObjectMovie& om_;
  std::map<int, std::string> hashes_;
};

nlohmann::json options_json(const TriangleDepthOptions& o) {
  const DisparityOptions& m = o.matching;
  return {{"max_disparities", o.max_disparities},
          {"radius_margin", o.radius_margin},
          {"consistency_tolerance", o.consistency_tolerance},
          {"block_size", m.block_size},
          {"uniqueness", m.uniqueness},
          {"lr_tolerance", m.lr_tolerance},
          {"anchors", m.anchors},
          {"max_anchors", m.max_anchors},
          {"corner_quality", m.corner_quality},
          {"corner_distance", m.corner_distance},
          {"anchor_window", m.anchor_window},
          {"anchor_min_ncc", m.anchor_min_ncc},
          {"anchor_margin", m.anchor_margin},
          {"anchor_tolerance", m.anchor_tolerance},
          {"refine", m.refine},
          {"smooth_lambda", m.smooth_lambda},
          {"smooth_sigma_color", m.smooth_sigma_color},
          {"anchor_weight", m.anchor_weight},
          {"anchor_radius", m.anchor_radius},
          {"anchor_reject", m.anchor_reject},
          {"anchor_color", m.anchor_color}};
}

// What a triangle's depth maps are computed from.
nlohmann::json inputs_json(const ObjectMovie& om, const Rectification& r, const TriangleDepthOptions& o,
                           ImageHashes& hashes) {
  nlohmann::json views = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) {
    const OmView& v = om.views[size_t(r.views[k])];
    const Intrinsics& in = v.intrinsics;
    views.push_back({{"view", r.views[k]},
                     {"image", v.image},
                     {"sha256", hashes(r.views[k])},
                     {"pan", v.pan},
                     {"tilt", v.tilt},
                     {"intrinsics", {in.fx, in.fy, in.cx, in.cy, in.width, in.height}}});
  }
  return {{"format", kCacheFormat}, {"version", kPreparedVersion},           {"radius", om.radius},
          {"views", views},         {"rectified_size", {r.width, r.height}}, {"options", options_json(o)}};
}

enum class CacheState { Fresh, Missing, Stale, Damaged };

// The cached entry's state; for a fresh one with `maps`, its depth maps.
CacheState read_entry(const fs::path& folder, int triangle, const nlohmann::json& inputs, const Rectification& r,
                      std::array<std::vector<float>, 3>* maps, std::string& why) {
  const fs::path record_path = entry_path(folder, triangle, "json"), exr = entry_path(folder, triangle, "exr");
  std::error_code ec;
  if (!fs::exists(record_path, ec)) return CacheState::Missing;
  nlohmann::json record;
  try {
    std::ifstream in(record_path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (json_too_deep_at(text) != std::string::npos) throw std::runtime_error("too deep");
    record = nlohmann::json::parse(text);
  } catch (const std::exception&) {
    why = record_path.string() + " is not JSON";
    return CacheState::Damaged;
  }
  if (!record.is_object() || !record.contains("inputs")) {
    why = record_path.string() + " has no /inputs";
    return CacheState::Damaged;
  }
  if (record["inputs"] != inputs) return CacheState::Stale;
  const std::string sha = sha256_file(exr.string());
  if (sha.empty() || !record.contains("sha256") || record["sha256"] != sha) {
    why = exr.string() + (sha.empty() ? " is missing" : " does not match its record's sha256");
    return CacheState::Damaged;
  }
  if (!maps) return CacheState::Fresh;
  Image image;
  try {
    image = read_image(exr);
  } catch (const InputError& e) {
    why = e.what();
    return CacheState::Damaged;
  }
  if (image.width != r.width || image.height != r.height) {
    why = exr.string() + " is not the rectification's size";
    return CacheState::Damaged;
  }
  for (int k = 0; k < 3; ++k) {
    auto it = std::find_if(image.channels.begin(), image.channels.end(),
                           [&](const ImageChannel& c) { return c.name == kDepthChannels[k]; });
    if (it == image.channels.end()) {
      why = exr.string() + " has no channel " + kDepthChannels[k];
      return CacheState::Damaged;
    }
    (*maps)[k] = std::move(it->values);
  }
  return CacheState::Fresh;
}

nlohmann::json stats_json(const TriangleDepthStats& s, double seconds) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairDepthStats& p : s.pairs)
    pairs.push_back({{"slots", p.slots},
                     {"scale", p.scale},
                     {"canvas", {p.width, p.height}},
                     {"num_disparities", p.num_disparities},
                     {"anchors", p.anchors}});
  return {{"pairs", pairs},
          {"object_pixels", s.pixels},
          {"checked", s.checked},
          {"rejected_by_views", s.rejected},
          {"anchors", s.anchors},
          {"rejected_by_anchors", s.rejected_by_anchors},
          {"object_radius", s.object_radius},
          {"seconds", seconds}};
}

// Writes the EXR (inverse depths as named float channels, RGB a viewable
// preview), then the record.
void write_entry(const fs::path& folder, int triangle, const nlohmann::json& inputs, const Rectification& r,
                 const std::array<std::vector<float>, 3>& maps, const TriangleDepthStats& stats, double seconds) {
  Image image;
  image.width = r.width;
  image.height = r.height;
  const size_t n = size_t(r.width) * size_t(r.height);
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const auto& m : maps)
    for (float v : m)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  image.rgba.assign(n * 4, 0.0f);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(maps[k][i])) {
        image.rgba[i * 4 + size_t(k)] = hi > lo ? (maps[k][i] - lo) / (hi - lo) : 1.0f;
        image.rgba[i * 4 + 3] = 1.0f;
      }
  for (int k = 0; k < 3; ++k) image.channels.push_back({kDepthChannels[k], maps[k]});
  const fs::path exr = entry_path(folder, triangle, "exr");
  ImageMetadata metadata;
  metadata.extra = {{"tdbvm_triangle", std::to_string(triangle)}};
  write_image(image, exr, ImageFormat::Exr, 32, metadata);
  const nlohmann::json record = {
      {"inputs", inputs}, {"sha256", sha256_file(exr.string())}, {"stats", stats_json(stats, seconds)}};
  write_text_atomically(entry_path(folder, triangle, "json"), record.dump(2) + "\n", "the cache record");
}

void check_triangle(const ViewTriangulation& t, int triangle) {
  if (triangle < 0 || triangle >= int(t.triangles.size()))
    throw InputError(t.source, "",
                     "triangle " + std::to_string(triangle) + " does not exist; expected 0.." +
                         std::to_string(int(t.triangles.size()) - 1));
}

// The triangle's views read and rectified.
void read_views(const ObjectMovie& om, PreparedTriangle& p) {
  for (int k = 0; k < 3; ++k) {
    p.originals[k] = read_image(om.folder / om.views[size_t(p.rectification.views[k])].image);
    p.rectified[k] =
        warp_image(p.originals[k], p.rectification.homographies[k], p.rectification.width, p.rectification.height);
  }
}

// Makes sure the triangle's entry is fresh; fills `p` (views and maps) when it
// is given or when the maps had to be computed. Returns whether they were
// computed; `repaired` when damaged.
bool ensure_entry(const ObjectMovie& om, const ViewTriangulation& t, int triangle, const PrepareOptions& o,
                  const CacheFolders& folders, const PrepareWarning& warn, ImageHashes& hashes, PreparedTriangle* p,
                  bool& repaired, double& seconds) {
  check_triangle(t, triangle);
  PreparedTriangle local;
  PreparedTriangle& out = p ? *p : local;
  out.triangle = triangle;
  out.rectification = rectify_triangle(om, t.triangles[size_t(triangle)]);
  const nlohmann::json inputs = inputs_json(om, out.rectification, o.depth, hashes);
  // The first folder holding a fresh entry wins; a damaged one is reported only when none does.
  std::string damage;
  for (const fs::path& folder : o.force ? std::vector<fs::path>{} : folders.read) {
    std::string why;
    const CacheState state =
        read_entry(folder, triangle, inputs, out.rectification, p ? &out.inverse_depth : nullptr, why);
    if (state == CacheState::Fresh) {
      if (p) read_views(om, out);
      return false;
    }
    if (state == CacheState::Damaged && damage.empty()) damage = why;
  }
  repaired = !damage.empty();
  if (repaired && warn) warn("warning: " + damage + "; recomputing triangle " + std::to_string(triangle));
  const auto start = std::chrono::steady_clock::now();
  read_views(om, out);
  TriangleDepthStats stats;
  out.inverse_depth = triangle_inverse_depth(out.rectification, out.rectified, o.depth, &stats);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_entry(folders.write, triangle, inputs, out.rectification, out.inverse_depth, stats, seconds);
  return true;
}

}  // namespace

void set_default_cache_root(const std::filesystem::path& root) { default_root() = root; }
const std::filesystem::path& default_cache_root() { return default_root(); }

std::string object_movie_key(const ObjectMovie& om) {
  std::ifstream in(om.manifest, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const OmView& v : om.views) {
    std::error_code ec;
    const fs::path image = om.folder / v.image;
    const auto size = fs::file_size(image, ec);
    const auto time = fs::last_write_time(image, ec).time_since_epoch().count();
    text.append(1, '\0').append(v.image).append(1, '\0');
    text.append(std::to_string(size)).append(1, ' ').append(std::to_string(time));
  }
  fs::path folder = fs::absolute(om.folder).lexically_normal();
  if (!folder.has_filename()) folder = folder.parent_path();  // "om/"
  std::string name = folder.filename().string();
  if (name.empty() || find_control_character(name) != std::string::npos) name = "object_movie";
  return name + "-" + sha256_text(text).substr(0, 16);
}

CacheFolders prepare_cache_folders(const ObjectMovie& om, const std::filesystem::path& cache_root) {
  const fs::path own = om.folder / kPreparedFolder;
  std::error_code ec;
  CacheFolders folders;
  if (!cache_root.empty())
    folders.write = cache_root / object_movie_key(om);
  else if (can_write_in(fs::exists(own, ec) ? own : om.folder))
    folders.write = own;
  else
    folders.write = user_cache_root() / object_movie_key(om);
  if (folders.write != own && fs::is_directory(own, ec)) folders.read.push_back(own);
  folders.read.push_back(folders.write);
  return folders;
}

PrepareSummary prepare_object_movie(const ObjectMovie& om, const ViewTriangulation& t, const PrepareOptions& o,
                                    const std::function<void(int, int)>& on_triangle, const PrepareWarning& warn) {
  PrepareSummary summary;
  summary.triangles = int(t.triangles.size());
  const CacheFolders folders = prepare_cache_folders(om, o.cache_root);
  summary.cache = folders.write;
  ImageHashes hashes(om);
  for (int i = 0; i < summary.triangles; ++i) {
    bool repaired = false;
    double seconds = 0.0;
    if (ensure_entry(om, t, i, o, folders, warn, hashes, nullptr, repaired, seconds)) {
      ++summary.computed;
      summary.compute_seconds += seconds;
    } else {
      ++summary.reused;
    }
    summary.repaired += repaired;
    if (on_triangle) on_triangle(i + 1, summary.triangles);
  }
  return summary;
}

PreparedTriangle load_prepared_triangle(const ObjectMovie& om, const ViewTriangulation& t, int triangle,
                                        const PrepareOptions& o, const PrepareWarning& warn, bool* computed) {
  ImageHashes hashes(om);
  PreparedTriangle p;
  bool repaired = false;
  double seconds = 0.0;
  const bool made =
      ensure_entry(om, t, triangle, o, prepare_cache_folders(om, o.cache_root), warn, hashes, &p, repaired, seconds);
  if (computed) *computed = made;
  return p;
}

}  // namespace pv
