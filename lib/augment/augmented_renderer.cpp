#include "augment/augmented_renderer.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/event_log.h"
#include "augment/layer_homography.h"
#include "augment/layer_warp.h"
#include "pano/dewarped_view.h"
#include "core/error.h"
#include "ibr/object_movie.h"
#include "image/image_io.h"
#include "pano/exposure.h"

namespace pv {
namespace {

std::string source_key(const OmPlacement& p) {
  return p.object_movie + (p.views == OmViewChoice::Nearest ? "|nearest" : "|morph");
}

// Rethrows an object movie's error with the placement that asked for it.
template <typename F>
auto for_placement(const std::string& where, const std::string& scene_file, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw with_context(e, "placement " + where + " of " + scene_file);
  }
}

}  // namespace

AugmentedRenderer::AugmentedRenderer(const Scene& scene, std::unique_ptr<GlContext> context)
    : scene_(scene), context_(std::move(context)) {
  const AugmentedScene& a = scene.augmented;
  panorama_ =
      load_panorama(a.panorama, a.cylindrical ? PanoProjection::Cylindrical : PanoProjection::Equirectangular, a.vfov);
  dewarper_ = std::make_unique<PanoramaDewarper>(*context_, panorama_);
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const OmPlacement& p = a.placements[i];
    const std::string key = source_key(p);
    if (sources_.count(key)) continue;
    for_placement(pointer(i), scene.file, [&] {
      ObjectMovie om = load_object_movie(p.object_movie);
      sources_[key] = std::make_unique<OmViewSource>(std::move(om), p.views,
                                                     [](const std::string& note) { log_note("note", note); });
      return 0;
    });
  }
  for (const CloseUpSpec& c : a.close_ups) {
    CloseUp close_up;
    close_up.file = c.image;
    close_up.image = read_image(c.image);
    close_up_raw_.push_back(close_up.image);
    close_up.image_points = c.image_points;
    close_up.view = c.view;
    close_up.view_points = c.view_points;
    close_ups_.push_back(std::move(close_up));
  }
  set_scene(scene);
}

AugmentedRenderer::~AugmentedRenderer() = default;

std::string AugmentedRenderer::pointer(size_t placement) const {
  return "/augmented_panorama/placements/" + std::to_string(placement);
}

double AugmentedRenderer::base_z_of(size_t placement) {
  const std::string& folder = scene_.augmented.placements[placement].object_movie;
  const auto known = base_z_.find(folder);
  if (known != base_z_.end()) return known->second;
  return base_z_[folder] = object_base_z(source_of(placement).object_movie());  // may read views: once per OM
}

OmViewSource& AugmentedRenderer::source_of(size_t placement) {
  return *sources_.at(source_key(scene_.augmented.placements[placement]));
}

void AugmentedRenderer::set_scene(const Scene& scene) {
  scene_ = scene;
  const AugmentedScene& a = scene_.augmented;
  info_ = {};
  for (size_t i = 0; i < a.srfs.size(); ++i) {
    const SrfSpec& s = a.srfs[i];
    const std::string at = "/augmented_panorama/srfs/" + std::to_string(i);
    const SrfClicks clicks{s.points[0], s.points[1], s.points[2], s.points[3]};
    SrfResult result;
    try {
      result = solve_srf(view_camera(s.view), clicks, scene_.file);
    } catch (const InputError& e) {
      throw with_context(e, scene_.file, at + "/points");
    }
    const auto chosen = std::find_if(result.solutions.begin(), result.solutions.end(),
                                     [&](const SrfSolution& x) { return x.right_handed != s.left_handed; });
    if (chosen == result.solutions.end())
      throw InputError(scene_.file, at + "/solution",
                       std::string("no ") + (s.left_handed ? "left" : "right") +
                           "-handed solution has every edge end in front of the panorama's center; expected \"" +
                           (s.left_handed ? "right_handed" : "left_handed") + "\"");
    info_.srfs.push_back(*chosen);
  }
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const OmPlacement& p = a.placements[i];
    const double base_z = p.has_base_z ? p.base_z : base_z_of(i);
    info_.base_z.push_back(base_z);
    info_.objects.push_back(place_object(info_.srfs[size_t(p.srf)], p, base_z));
  }
  if (a.exposure != close_up_exposure_) {  // a close-up is in the panorama's units: exposed as it is
    for (size_t i = 0; i < close_ups_.size(); ++i) {
      close_ups_[i].image = close_up_raw_[i];
      apply_exposure(close_ups_[i].image, a.exposure);
    }
    close_up_exposure_ = a.exposure;
  }
  close_up_views_.clear();
  for (size_t i = 0; i < close_ups_.size(); ++i) {
    const std::string at = "/augmented_panorama/close_ups/" + std::to_string(i);
    try {
      close_up_views_.push_back(close_up_view(close_ups_[i], close_up_homography(close_ups_[i], scene_.file)));
    } catch (const InputError& e) {
      throw with_context(e, scene_.file, at);
    }
  }
  info_.view = a.view;
  if (a.hop.close_up >= 0) {
    info_.view = hop_view(info_.view, close_up_views_[size_t(a.hop.close_up)], a.hop.progress);
    info_.close_up_alpha = a.hop.progress;
  }
}

void AugmentedRenderer::draw_shadows(Image& image, const PinholeCamera& camera) {
  const AugmentedScene& a = scene_.augmented;
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const ShadowSpec& s = a.placements[i].shadow;
    if (!s.enabled) continue;
    const SrfSolution& srf = info_.srfs[size_t(a.placements[i].srf)];
    const PlacedObject& object = info_.objects[i];
    const glm::dvec3 light = glm::normalize(srf.rotation * s.light);
    const OmViewImage& map = for_placement(pointer(i) + "/shadow", scene_.file, [&]() -> const OmViewImage& {
      return source_of(i).view(orf_direction(object, light));
    });
    const glm::dmat3 h =
        view_homography(camera, shadow_points(object, map, light, shadow_plane(srf, s.plane), info_.base_z[i]));
    const WarpedLayer layer = warp_layer(map.image, h, image.width, image.height, s.softness * map.image.height);
    darken(image, layer, s.opacity);
  }
}

void AugmentedRenderer::draw_objects(Image& image, const PinholeCamera& camera) {
  const AugmentedScene& a = scene_.augmented;
  std::vector<size_t> order(a.placements.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {  // far to near
    return glm::length(info_.objects[x].center) > glm::length(info_.objects[y].center);
  });
  for (size_t i : order) {
    const PlacedObject& object = info_.objects[i];
    const OmViewImage& view = for_placement(pointer(i), scene_.file, [&]() -> const OmViewImage& {
      return source_of(i).view(observation_direction(object));
    });
    composite_over(image, warp_layer(view.image, object_homography(camera, object, view, info_.base_z[i]), image.width,
                                     image.height));
  }
}

Image AugmentedRenderer::render(int) {
  const PinholeCamera camera = view_camera(info_.view);
  Image image = dewarper_->render(info_.view);
  // The panorama's radiance is scaled to display; the object movies' views are display-referred already.
  apply_exposure(image, scene_.augmented.exposure);
  // A close-up is a sharper shot of the background: it fades in under the shadows and objects.
  const AugmentedScene& a = scene_.augmented;
  if (a.hop.close_up >= 0 && info_.close_up_alpha > 0.0)
    composite_close_up(image, camera, close_ups_[size_t(a.hop.close_up)], close_up_views_[size_t(a.hop.close_up)],
                       info_.close_up_alpha);
  draw_shadows(image, camera);
  draw_objects(image, camera);
  return image;
}

ImageMetadata AugmentedRenderer::metadata(int frame) const {
  ImageMetadata m;
  m.scene_hash = scene_.hash;
  const PinholeCamera camera = view_camera(info_.view);
  glm::mat4 w2c(1.0f);  // OpenEXR's camera looks down -z: rows r, u, -f
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w2c[c][r] = static_cast<float>((r == 0 ? 1.0 : -1.0) * camera.R[c][r]);
  m.world_to_camera = w2c;
  char view[160];
  std::snprintf(view, sizeof(view), "pan %.6g, tilt %.6g, focal px %.6g", info_.view.pan, info_.view.tilt,
                focal_length_px(info_.view));
  m.extra = {{"frame", std::to_string(frame)},
             {"backend", context_->info().backend},
             {"renderer", context_->info().renderer},
             {"panorama", panorama_.file},
             {"view", view},
             {"placements", std::to_string(scene_.augmented.placements.size())}};
  return m;
}

int AugmentedRenderer::morphs() const {
  int n = 0;
  for (const auto& [key, source] : sources_) n += source->morphs();
  return n;
}

}  // namespace pv
