// polyview augment: frames of an augmented panorama (the augmented-panoramas paper, Fig. 8): the
// background (the GPU dewarp of the panorama, a close-up fading in over it during a hop), then
// each placement's shadow, then the objects far to near. One GL context and one panorama texture serve
// every frame; object-movie views are kept while their direction does not change.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "augment/om_view_source.h"
#include "augment/placed_object.h"
#include "gpu/context.h"
#include "pano/close_up.h"
#include "pano/dewarp.h"
#include "pano/panorama.h"
#include "pano/srf.h"
#include "render/frame_renderer.h"

namespace pv {

// What a frame drew, for tests and logs.
struct AugmentedFrameInfo {
  DewarpedView view;                  // after the hop
  std::vector<PlacedObject> objects;  // in scene order
  std::vector<double> base_z;         // per placement, ORF
  std::vector<SrfSolution> srfs;      // the chosen solution of each SRF
  double close_up_alpha = 0.0;
};

class AugmentedRenderer : public FrameRenderer {
 public:
  // Loads the panorama, the object movies and the close-ups the scene names. Throws InputError.
  AugmentedRenderer(const Scene& scene, std::unique_ptr<GlContext> context);
  AugmentedRenderer(const Scene& scene, Backend backend) : AugmentedRenderer(scene, create_gl_context(backend)) {}
  ~AugmentedRenderer() override;

  // Solves the SRFs and places the objects; throws InputError for degenerate clicks, a missing
  // Necker solution or a close-up whose points are degenerate.
  void set_scene(const Scene& scene) override;
  Image render(int frame) override;
  ImageMetadata metadata(int frame) const override;

  const AugmentedFrameInfo& info() const { return info_; }
  // Novel views morphed so far, over every object movie.
  int morphs() const;

 private:
  OmViewSource& source_of(size_t placement);
  double base_z_of(size_t placement);  // the manifest's, else estimated from the masks
  void draw_shadows(Image& image, const PinholeCamera& camera);
  void draw_objects(Image& image, const PinholeCamera& camera);
  std::string pointer(size_t placement) const;

  Scene scene_;
  std::unique_ptr<GlContext> context_;
  Panorama panorama_;
  std::unique_ptr<PanoramaDewarper> dewarper_;
  std::map<std::string, std::unique_ptr<OmViewSource>> sources_;  // by folder and view choice
  std::map<std::string, double> base_z_;                          // the OM's base_z, by folder
  std::vector<CloseUp> close_ups_;   // images at the scene's exposure (close_up_raw_ scaled)
  std::vector<Image> close_up_raw_;  // as read: linear, in the panorama's units
  double close_up_exposure_ = 0.0;
  std::vector<DewarpedView> close_up_views_;
  AugmentedFrameInfo info_;
};

}  // namespace pv
