// The double-precision reference of the landmark step, written straight from
// the rules of docs/landmarks.md: blobs by a flood fill of each colour's pixels
// (with the core's run capacity counted the same way), pairs and the axis
// points by the same integer rules (the doc gives every rounding), the
// geometry in double. It shares declared data with the core (the constants of
// landmarks.hpp, kLandmarks, kHoughTrig), never code; each stage takes the
// core's previous stage's output where a test wants it.
#ifndef TURF_REFERENCE_LANDMARKS_HPP
#define TURF_REFERENCE_LANDMARKS_HPP

#include <vector>

#include "reference/camera_geometry.hpp"
#include "turf/landmarks.hpp"

namespace turf {
namespace ref {

struct ColourBlobD {
  CdtBit colour;
  int pixels, x_min, y_min, x_max, y_max;
  double sum_x, sum_y, sum_xx, sum_yy, sum_xy;  // exact integers
};

struct ColourBlobsD {
  std::vector<ColourBlobD> blobs;  // at most kMaxColourBlobs, in raster order of their first pixel
  int runs_dropped = 0, blobs_dropped = 0;
};
ColourBlobsD find_colour_blobs(const Frame& frame);
// The core's blobs as the reference's (to feed the next stage the same input).
ColourBlobsD from_core(const ColourBlobs& blobs);

// How the distance is taken from the pillar's shape (docs/landmarks.md,
// "Why the apparent height"): the core uses `height`.
enum class LandmarkDistanceRule { height, boundary, width, centres };

struct SightingD {
  int landmark, top_blob, bottom_blob, pixels;
  double top_x, top_y, bottom_x, bottom_y, centre_x, centre_y;  // pixels
  double top_mx, top_my, bottom_mx, bottom_my;  // the bands' centroids (pixels): the centres rule's rays
  // (w / 2)(cos phi, sin phi), w the mean of the bands' widths: the width rule's
  // rays are those of centre -+ this (pixels).
  double half_width_x, half_width_y;
  bool clipped;
  Status status;
  double distance_mm, bearing_deg;  // when status is ok
};

struct SightingsD {
  std::vector<SightingD> sightings;
  int dropped = 0;
  Status tilt = Status::ok;
};

// pair_landmarks's rules, phi in degrees (taken on the 2 deg grid, as the core's).
SightingsD pair_landmarks(const ColourBlobsD& blobs, double phi_deg);

// measure_landmark's geometry by `rule` (the sighting's status, distance and
// bearing are set; a sighting that is not ok is left as it is).
void measure_landmark(const Transform& transform, const CameraConstants& camera, CameraKind kind,
                      LandmarkDistanceRule rule, SightingD* sighting);

// The whole step: blobs, the image tilt of `transform`, pairs, each usable
// pair measured by `rule`.
struct LandmarksD {
  ColourBlobsD blobs;
  SightingsD sightings;
};
LandmarksD extract_landmarks(const Frame& frame, const Transform& transform, const CameraConstants& camera,
                             CameraKind kind, LandmarkDistanceRule rule = LandmarkDistanceRule::height);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_LANDMARKS_HPP
