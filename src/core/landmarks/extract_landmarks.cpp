// The landmark step of one frame (landmarks.hpp): blobs, pairs along the
// image tilt, each usable pair measured.
#include "turf/landmarks.hpp"

namespace turf {

Status extract_landmarks(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                         ColourWorkspace* workspace, LandmarkResult* out) noexcept {
  if (workspace == nullptr || out == nullptr) return Status::invalid_argument;
  (void)find_colour_blobs(frame, workspace, &out->blobs);
  Angle phi{0};
  const Status tilt = image_tilt(transform, &phi);
  LandmarkSightings& sightings = out->sightings;
  if (tilt != Status::ok) {
    sightings.count = 0;
    sightings.dropped = 0;
    sightings.tilt = tilt;
    return Status::ok;
  }
  (void)pair_landmarks(out->blobs, phi, &sightings);
  for (std::int32_t i = 0; i < sightings.count; ++i) (void)measure_landmark(transform, camera, &sightings.sightings[i]);
  return Status::ok;
}

}  // namespace turf
