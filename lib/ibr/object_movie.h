// polyview ibr: the object movie (OM) of the augmented-panoramas paper: a folder of RGBA views of
// one object (alpha = the object's mask) and manifest.json with each view's direction and intrinsics.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace pv {

inline constexpr const char* kManifestName = "manifest.json";
inline constexpr const char* kManifestFormat = "polyview-object-movie";
// Version 2 measures pan as core/pan_tilt.h does (clockwise seen from above); version 1's pans
// turned the other way and are read negated.
inline constexpr int kManifestVersion = 2;
// The most views one object movie has: om capture makes no more, a manifest may list no more.
inline constexpr int kMaxObjectMovieViews = 100000;

// A pinhole camera's intrinsics in pixels. Pixel (0, 0)'s center is at (0, 0), x right, y down
// (OpenCV's convention): a centred principal point is ((width - 1) / 2, (height - 1) / 2).
struct Intrinsics {
  double fx = 0.0, fy = 0.0;  // focal lengths, pixels, > 0
  double cx = 0.0, cy = 0.0;  // principal point, pixels
  int width = 0, height = 0;  // image size, pixels, 1..16384
};

// One view: its image and the direction it was taken from, in the object frame (ORF): the
// camera sits at radius * (cos tilt cos pan, cos tilt sin pan, sin tilt) and looks at the origin.
struct OmView {
  std::string image;  // file name, relative to the OM's folder
  double pan = 0.0;   // degrees, about the ORF's z axis from its x axis, in [-360, 360]
  double tilt = 0.0;  // degrees, above the ORF's x-y plane, in [-90, 90]
  Intrinsics intrinsics;
};

// The paper's object reference frame (ORF) in the coordinates of the scene the OM was captured
// from (world): origin at the rotation center C_O, x towards the camera of pan 0, tilt 0, z up.
// Informational for the image path (which works in the ORF); a real OM may leave the default.
struct ObjectFrame {
  glm::dvec3 origin{0.0};
  glm::dvec3 x{1.0, 0.0, 0.0};  // unit
  glm::dvec3 z{0.0, 0.0, 1.0};  // unit, orthogonal to x
};

// How a captured OM was made (absent for others): for records, not used by the image path.
struct CaptureRecord {
  std::string source;   // the scene or mesh it was rendered from
  double jitter = 0.0;  // degrees: each angle perturbed by up to this much (the views hold the true angles)
  int seed = 0;         // of the jitter
};

struct ObjectMovie {
  std::filesystem::path folder;  // where the images are (the manifest's folder)
  std::string manifest;          // the manifest's path as given, for messages
  double radius = 1.0;           // rho: the acquisition sphere's radius, ORF units, > 0
  // The ORF z of the object's lowest point, the plane it stands on (an augmented panorama puts
  // it on the SRF's plane). Optional in the manifest ("base_z"): a capture writes it from the mesh.
  bool has_base_z = false;
  double base_z = 0.0;
  ObjectFrame frame;
  CaptureRecord capture;
  std::vector<OmView> views;  // at least 1; no two with the same direction
};

// Reads and validates `path` (the OM's folder, or its manifest file). Every view's image must
// exist and be readable; its header (read through the image module) must match the view's
// intrinsics, have an alpha channel, and be the same size as every other view's. Throws
// InputError "manifest.json: /views/3/image: what is wrong; what was expected".
ObjectMovie load_object_movie(const std::filesystem::path& path);

// Validates a parsed manifest (no image access); `manifest` names it in messages, `folder` is
// where its images are. load_object_movie = this + the image checks.
ObjectMovie parse_object_movie(const nlohmann::json& document, const std::string& manifest,
                               const std::filesystem::path& folder);

// The manifest's JSON (keys = the struct fields' names; numbers exactly round-trippable).
nlohmann::json object_movie_json(const ObjectMovie& om);

// Writes om.folder / manifest.json atomically (a temporary file renamed). Throws RuntimeFailure.
void write_manifest(const ObjectMovie& om);

}  // namespace pv
