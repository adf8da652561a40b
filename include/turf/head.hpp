// turf: the active head (thesis sec. 7.2.1, future work): choose where to look
// from what the particle filter knows. For each head pose the caller could
// take, a subsample of the particles predicts which walls, painted lines and
// landmarks that pose would show, and each feature is scored by what a reading
// of it would tell the cloud (the Gaussian information of the reading against
// the cloud's spread). The pose with the most expected information wins.
// Integers only, no heap, the caller's workspace; deterministic (no random
// draw). Criterion, approximations and what they cost: docs/head.md.
#ifndef TURF_HEAD_HPP
#define TURF_HEAD_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/fixed.hpp"
#include "turf/localization.hpp"
#include "turf/status.hpp"

namespace turf {

// At most this many head poses a call.
constexpr int kMaxHeadViews = 16;
// The particles drawn (systematically, by weight) for the cloud's spread, and
// every kHeadViewStride-th of them for the views: 32 and 8 (docs/head.md
// measures what fewer or more cost and buy).
constexpr int kHeadMomentShift = 5;
constexpr int kHeadMomentSamples = 1 << kHeadMomentShift;
constexpr int kHeadViewStride = 4;
constexpr int kHeadViewSamples = kHeadMomentSamples / kHeadViewStride;

// What a head pose lets the robot see, in Sigma_robot (bearings counter-
// clockwise from the forward axis, like zeta): the image's right and left
// edges (bearing_left - bearing_right in (0, 180) deg), the ground distances
// between which walls and painted lines count (line_near: where the image's
// bottom edge meets the field; line_far: the farthest reading the caller
// trusts) and those between which landmarks count, measured from the robot's
// origin to the feature. `walls`, `painted_lines` and `landmarks`: which
// features this pose's readings report (the thesis's robot tilts up for
// landmarks, down for walls/lines; its simulator read painted lines only).
struct HeadView {
  HeadAngles head;
  Angle bearing_right, bearing_left;
  bool walls, painted_lines, landmarks;
  mm_q4 line_near, line_far;
  mm_q4 landmark_near, landmark_far;
};

// What make_head_view is asked for, beyond the geometry.
struct HeadLooks {
  bool walls, painted_lines, landmarks;
  mm_q4 line_far;                     // e.g. 1500 mm, the wall/line step's trusted range
  mm_q4 landmark_near, landmark_far;  // e.g. 400 and 1800 mm
};

// A HeadView from the camera geometry: the bearings where the image's left
// and right edge columns meet the horizon (the horizontal direction of the
// plane through the lens and the column: the floor's edges far away);
// line_near the distance of the ground point at the middle of the bottom
// edge, line_far the least of looks.line_far and the distance of the ground
// point at the middle of the top edge (when that ray meets the field). A pose
// whose bottom edge does not meet the field within line_far sees no wall or
// line: `walls` and `painted_lines` are then false whatever looks asks.
// Statuses: those of camera_transform (joint_out_of_range,
// impossible_posture, invalid_argument), invalid_argument (a null pointer,
// looks' distances negative, landmark_near > landmark_far, or the edges'
// bearings not 0 .. 180 deg apart).
Status make_head_view(const RobotConstants& robot, const CameraModel& camera, const HeadAngles& head,
                      const LegHeights& legs, const HeadLooks& looks, HeadView* out) noexcept;

// A view's score: the expected information of its readings, in 1/256 bit,
// summed over the kHeadViewSamples samples (so a view that every sample
// predicts to show a reading worth one bit scores 8 * 256 = 2048).
struct HeadChoice {
  std::int32_t view;  // the index of the best view; the lowest on equal scores
  std::uint32_t score[kMaxHeadViews];
  std::int32_t view_count;
};

// For each view and each of kHeadViewSamples samples, the walls and lines in
// view (the line's point nearest the robot within the view's bearings, inside
// line_near .. line_far and on the feature's part inside the field) and the
// landmarks in view (inside the bearings and landmark_near .. landmark_far);
// each sample's view scores the best of its walls/lines (one reading of them a
// frame) plus every landmark (each read). A feature's worth is
//   1/2 log2(1 + a / sigma_a^2) + 1/2 log2(1 + b / sigma_b^2)
// with a, b the cloud's variance along what the reading measures (a line's
// normal and the heading; a landmark's direction and across it with the
// heading) and sigma the reading's noise (eq. 4.3.12-4.3.13 with the filter's
// zeta scale; the filter's landmark noise) at the cloud mean's distance.
// Positions are taken in whole mm, within +-32,767 mm. The filter is not changed; workspace->poses holds the samples after the
// call. Statuses: invalid_argument (a null pointer, view_count outside 1 ..
// kMaxHeadViews, a view whose bearings are not 0 .. 180 deg apart or whose
// distances are negative or reversed, filter params check_filter_params
// refuses), domain_error (the weights sum to 0); *out untouched on failure.
Status choose_head(const ParticleFilter& filter, const HeadView* views, std::int32_t view_count,
                   FilterWorkspace* workspace, HeadChoice* out) noexcept;

}  // namespace turf

#endif  // TURF_HEAD_HPP
