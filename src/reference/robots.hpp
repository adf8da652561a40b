// The double-precision reference of the robot step (thesis sec. 2.4),
// written straight from the rules of docs/robots.md: the median by counting
// each pixel's nine neighbours, the robots by a flood fill of sticker pixels,
// the centres by sorting, the searches in double. It shares declared data
// with the core (kHoughTrig, the constants and enums of robots.hpp), never
// code; each stage takes the core's previous stage's output.
#ifndef TURF_REFERENCE_ROBOTS_HPP
#define TURF_REFERENCE_ROBOTS_HPP

#include <vector>

#include "reference/camera_geometry.hpp"
#include "turf/robots.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace ref {

// Sec. 2.4.2: planes[y][x], the three bits after the median.
using Planes = std::vector<std::vector<std::uint8_t>>;
Planes median_filter(const Frame& frame);
Planes from_core(const RobotPlanes& planes);

// Sec. 2.4.3: the robots' stickers and centres (pixels; centres on the half-pixel grid).
struct BlobD {
  Team team;
  int pixels, x_min, y_min, x_max, y_max;
  double centre_x, centre_y;
};
std::vector<BlobD> find_stickers(const Planes& planes);
// The runs beyond kMaxStickerRuns, both teams (StickerBlobs::runs_dropped).
int sticker_runs_dropped(const Planes& planes);

// The 41 searches and the foot pixel; phi in degrees.
struct SearchD {
  int phi_step;
  double step_x, step_y;  // (-sin, cos)
  double start_x[kFootSearches], start_y[kFootSearches];
  SearchResult result[kFootSearches];
  int pixel_x[kFootSearches], pixel_y[kFootSearches], distance[kFootSearches];
  bool found;
  int chosen, foot_x, foot_y;
  int carpet_distance;  // back from the found sample while the unfiltered C-image is dark green
};
SearchD search_foot(const Frame& frame, const Planes& planes, double centre_x, double centre_y, double phi_deg);

// The foot on the field (mm, Sigma_robot) and its distance.
struct FootObservationD {
  Status status;
  double x_mm, y_mm, distance_mm;
};
FootObservationD observe_foot(const SearchD& search, FootRule rule, const Transform& transform,
                          const CameraConstants& camera, CameraKind kind);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_ROBOTS_HPP
