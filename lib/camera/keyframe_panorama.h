// polyview camera: the widgets paper's keyframe panorama (section 11): ROI centers by ray casting,
// vertices clustered by nearest center (optional occlusion check), eq. 5 blending, destinations.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camera/singh.h"
#include "mesh/ray_caster.h"

namespace pv {

// Eq. 5 as printed ("paper": each side of a border reaches w = 0 there, so the two sides are drawn
// by opposite cameras), or the default "continuous" form (both sides reach 1/2 at the border).
enum class PanoramaBlend { Continuous, Paper };
const char* panorama_blend_name(PanoramaBlend blend);  // "continuous", "paper"

// Everything the panorama functions read; each reads only its part. Mirrors the scene's
// "panorama" object. file and the pointers only locate diagnostics.
struct PanoramaOptions {
  bool occlusion = false;                           // the occlusion check (section 11.2, Fig. 15)
  PanoramaBlend blend = PanoramaBlend::Continuous;  // eq. 5 form
  std::optional<float> r_out;  // world units, > 0; default per pair: half the distance of the two centers
  std::optional<float> r_in;   // world units, >= 0, < r_out; default: half of the pair's r_out
  std::vector<glm::vec2>
      destinations;  // canonical screen, one per keyframe; empty: ROI centers seen by the average camera
  std::optional<glm::vec3> model_center;  // world; default: center of the vertices' bounding box (occlusion thresholds)
  std::string file;                       // the scene file
  std::string pointer = "/panorama";      // JSON pointer of the panorama object (r_in, r_out, destinations)
  std::string keyframes_pointer = "/panorama/keyframes";  // keyframe i is reported at keyframes_pointer + "/" + i
};

// What depends only on the mesh and the keyframes: compute it once per keyframe set and reuse it
// across the frames of a sequence.
struct PanoramaClusters {
  std::vector<glm::vec3> centers;  // world: ROI center O_i of each keyframe (first hit of its view ray)
  std::vector<int> nearest;        // per vertex: keyframe with the nearest center (i_closestcam; lowest index on ties)
  std::vector<int> cluster;        // per vertex: its ROI after the occlusion check (= nearest when off)
  std::vector<float> depth_thresholds;  // per keyframe: view depth (world units along its forward) of the model
                                        // center, depth_i of section 11.2; empty when the check is off
  glm::vec3 model_center{0.0f};         // world: the center the thresholds were taken from
  size_t switched = 0;                  // vertices the occlusion check moved (cluster != nearest)
};

// The eq. 5 fall-off between neighbouring keyframes i and i + 1.
struct PanoramaPair {
  float distance = 0.0f;  // world: |O_(i+1) - O_i|
  float r_in = 0.0f;      // world units
  float r_out = 0.0f;     // world units
};

// The cameras of the panorama.
struct PanoramaCameras {
  PvCamera average_camera{};            // keyframe parameters averaged, rotation by quaternion (section 11.4)
  std::vector<glm::vec2> destinations;  // canonical screen: where each keyframe's ROI center is shown
  std::vector<PvCamera> cameras;        // the keyframes, each cop shifted so that it puts its own ROI center
                                        // at its destination; what the `points` blend projects with
};

struct KeyframePanorama {
  std::vector<PanoramaPair> pairs;  // n - 1
  std::vector<PvWeights> weights;   // per vertex: keyframe k's weight is pv_weight_at(w, k); they sum to 1
  PanoramaCameras view;
};

// Section 11.2. Ray from each keyframe's eye along its forward, from its near plane on; each
// vertex to the nearest center; with options.occlusion, a vertex whose view depth in that
// keyframe exceeds the keyframe's depth threshold goes to the keyframe whose view direction is
// most opposed to its normal (smallest dot(normal, forward)). positions, normals: world, every
// mesh concatenated (normals unused, and may be empty, when the check is off).
// Throws InputError: fewer than 2 or more than 16 keyframes (at keyframes_pointer), a keyframe
// whose ray misses the model, or whose center coincides with an earlier keyframe's (at its
// pointer); std::invalid_argument when normals and positions differ in count with the check on.
PanoramaClusters cluster_keyframes(std::span<const PvCamera> keyframes, std::span<const glm::vec3> positions,
                                   std::span<const glm::vec3> normals, const RayCaster& caster,
                                   const PanoramaOptions& options);

// The radii of each neighbouring pair. Throws InputError (at pointer/r_out or pointer/r_in) for
// r_out <= 0, r_in < 0, or r_in >= r_out for some pair.
std::vector<PanoramaPair> panorama_pairs(const PanoramaClusters& clusters, const PanoramaOptions& options);

// Eq. 5a-5c per vertex. For a vertex V of cluster i and each neighbour j = i - 1, i + 1 in
// keyframe order (the first and the last have one), with d = |O_j - O_i| and
// LV = dot(V - O_i, (O_j - O_i) / d) (eq. 5a along the unit direction), f = eq. 5b with the pair's
// radii (1 below r_in, g((LV - r_in) / (r_out - r_in)) between, 0 beyond r_out), C_j's share is
//   Paper:      s_j = 1 - f(LV)                         (eq. 5c: C_i gets w = f(LV), C_j 1 - w)
//   Continuous: s_j = (1 - f(LV) + f(d - LV)) / 2
// d - LV is V's LV measured from O_j, so the continuous share is the mean of what eq. 5 gives C_j
// from either side of the border: one function of V whichever cluster V is in, continuous across
// the border (the bisector plane, LV = d / 2, where both sides give exactly 1/2) for any radii.
// With the default radii it is (1 - f(LV)) / 2, half the paper's share, inside each cluster.
// If the two shares sum over 1 they are scaled to sum 1 (section 9.1); C_i gets the rest.
// A vertex the occlusion check moved is drawn by its new keyframe alone (weight 1): it lies
// nearer another center, so LV > r_out and eq. 5 would hand it back to the keyframe that hides it.
std::vector<PvWeights> panorama_weights(const PanoramaClusters& clusters, std::span<const PanoramaPair> pairs,
                                        std::span<const glm::vec3> positions, PanoramaBlend blend);

// Section 11.4. Throws InputError: destinations given but not one per keyframe (at
// pointer/destinations); without them, a ROI center not in front of the average camera (at its
// keyframe's pointer: it has no initial destination).
PanoramaCameras panorama_cameras(std::span<const PvCamera> keyframes, const PanoramaClusters& clusters,
                                 const PanoramaOptions& options);

// The three above: what a frame needs once the clusters are known.
KeyframePanorama make_keyframe_panorama(std::span<const PvCamera> keyframes, const PanoramaClusters& clusters,
                                        std::span<const glm::vec3> positions, const PanoramaOptions& options);

}  // namespace pv
