// polyview scene: the "augmented_panorama" section of a scene (the augmented-panoramas paper,
// docs/AUGMENTED.md): a panorama, the view browsing it, shadow reference frames from four clicks,
// object movies placed on them with their shadows, and close-ups to hop to.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camera/panorama_view.h"  // DewarpedView: the views below

namespace pv {

// A shadow reference frame: the four clicked vertices (O, then the ends of the edges x, y, z) of a
// cuboid in a dewarped view, and which of the two Necker solutions to use.
struct SrfSpec {
  std::string id;
  DewarpedView view;                 // the view the points were clicked in (width, height required)
  std::array<glm::dvec2, 4> points;  // pixels: O, X, Y, Z
  bool left_handed = false;          // which of the Necker pair: the right-handed one unless asked
};

enum class ShadowPlane { XY, YZ, XZ };
inline constexpr const char* kShadowPlaneNames[] = {"x-y", "y-z", "x-z"};
constexpr const auto& enum_names(ShadowPlane) { return kShadowPlaneNames; }

// The shadow of a placement: parallel light, the OM's view from the light's direction, its alpha
// projected onto one plane of the SRF, darkening the background.
struct ShadowSpec {
  bool enabled = false;
  glm::dvec3 light{0.0, 0.0, 1.0};  // towards the light, in the SRF's axes (z = the x-y plane's normal)
  ShadowPlane plane = ShadowPlane::XY;
  double opacity = 0.6;   // in [0, 1]: how much of the background's light the shadow takes
  double softness = 0.0;  // Gaussian blur of the shadow map, sigma as a fraction of the map's height
};

enum class OmViewChoice { Morph, Nearest };
inline constexpr const char* kOmViewChoiceNames[] = {"morph", "nearest"};
constexpr const auto& enum_names(OmViewChoice) { return kOmViewChoiceNames; }

// An object movie placed on an SRF's x-y plane.
struct OmPlacement {
  std::string object_movie;  // resolved path of the OM's folder or manifest
  int srf = 0;               // index into srfs ("srf": id)
  glm::dvec2 position{0.0};  // on the SRF's x-y plane, from O, SRF units (|O - C_P| = 1000)
  double scale = 1.0;        // SRF units per ORF unit, > 0
  double yaw = 0.0;          // degrees about the SRF's z axis
  glm::dmat3 rotation{1.0};  // the object's own rotation (3 DOF, in the ORF), after the yaw
  bool has_base_z = false;   // the ORF z that touches the plane: given, else the OM's, else estimated
  double base_z = 0.0;
  OmViewChoice views = OmViewChoice::Morph;  // t-DBVM novel views, or the nearest captured view
  ShadowSpec shadow;
};

// A close-up shot taken from the panorama's center: its image, four points in it and the same
// four in a dewarped view.
struct CloseUpSpec {
  std::string id;
  std::string image;  // resolved path
  std::array<glm::dvec2, 4> image_points;
  DewarpedView view;  // the view view_points were clicked in (width, height required)
  std::array<glm::dvec2, 4> view_points;
};

// A hop: the view moves from the browsing view to the close-up's while it fades in.
struct HopSpec {
  int close_up = -1;      // index into close_ups; -1: no hop
  double progress = 0.0;  // in [0, 1], usually animated: 0 = the browsing view, 1 = the close-up
};

struct AugmentedScene {
  std::string panorama;  // resolved path
  bool cylindrical = false;
  double vfov = 0.0;      // cylindrical only: degrees, 0 = from the aspect
  double exposure = 0.0;  // EV for PNG output (EXR stays linear)
  DewarpedView view;      // width and height are the output's
  std::vector<SrfSpec> srfs;
  std::vector<OmPlacement> placements;
  std::vector<CloseUpSpec> close_ups;
  HopSpec hop;
};

}  // namespace pv
