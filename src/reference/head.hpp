// The double-precision reference of the active head (include/turf/head.hpp,
// docs/head.md): the same criterion written in double with libm: the views
// from the reference camera geometry, the cloud's spread as population
// moments of the same systematic samples, each feature's worth with exact
// log2 and eq. 4.3.12-4.3.13 from their printed coefficients, the views' tests
// in mm and deg. It shares declared data with the core (kFieldLines,
// kLandmarks, the filter's parameters, the sample and view counts) and the
// rays' grid (move_particle's 2,048 directions, as the SRL reference does).
#ifndef TURF_REFERENCE_HEAD_HPP
#define TURF_REFERENCE_HEAD_HPP

#include <cstdint>
#include <vector>

#include "reference/localization.hpp"
#include "turf/head.hpp"

namespace turf {
namespace ref {

struct HeadViewD {
  double bearing_right, bearing_left;  // deg, counter-clockwise from the forward axis
  bool walls, painted_lines, landmarks;
  double line_near, line_far, landmark_near, landmark_far;  // mm
};
HeadViewD from_core(const HeadView& v);

// make_head_view in double (the reference camera transform and ground
// points): false where the core's would fail.
bool make_head_view(const RobotConstants& robot, const CameraConstants& camera, CameraKind kind,
                    const HeadAngles& head, const LegHeights& legs, const HeadLooks& looks, HeadViewD* out);

// The indices of the kHeadMomentSamples systematic samples (pointers at
// (k + 1/2) W / 64), exactly as the core takes them.
std::vector<int> head_samples(const std::vector<std::uint32_t>& weights);

// Every view's score in bits (summed over the kHeadViewSamples samples) and
// the best view (the lowest index on equal scores).
struct HeadScoresD {
  std::vector<double> score;
  int view = 0;
};
HeadScoresD choose_head(const std::vector<PoseD>& poses, const std::vector<std::uint32_t>& weights,
                        const FilterParams& params, const std::vector<HeadViewD>& views);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_HEAD_HPP
