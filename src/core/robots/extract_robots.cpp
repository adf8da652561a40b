// The whole robot step of a frame (thesis sec. 2.4): every stage of
// robots.hpp in order.
#include <cstdint>

#include "turf/robots.hpp"

namespace turf {

Status extract_robots(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                      FootRule rule, RobotWorkspace* workspace, RobotResult* out) noexcept {
  if (workspace == nullptr || out == nullptr || (rule != FootRule::pixel && rule != FootRule::edge)) {
    return Status::invalid_argument;
  }
  RobotWorkspace& w = *workspace;
  Status s = median_filter(frame, &w.planes);
  if (s != Status::ok) return s;
  StickerBlobs blobs;
  s = find_stickers(w.planes, &w.stickers, &blobs);
  if (s != Status::ok) return s;
  Angle phi{0};
  out->tilt = image_tilt(transform, &phi);
  out->runs_dropped = blobs.runs_dropped;
  out->count = blobs.count;
  for (int i = 0; i < blobs.count; ++i) {
    out->blobs[i] = blobs.blobs[i];
    RobotObservation& o = out->observations[i];
    if (out->tilt != Status::ok) {
      o = RobotObservation{out->tilt, GroundPoint{0, 0}, 0, false};
      continue;
    }
    s = search_foot(frame, w.planes, blobs.blobs[i], phi, &out->searches[i]);
    if (s != Status::ok) return s;
    (void)observe_foot(out->searches[i], rule, transform, camera, &o);  // its status is the observation's
  }
  return Status::ok;
}

}  // namespace turf
