// process_frame's default settings (process_frame.hpp).
#include "turf/process_frame.hpp"
#include "turf/tables.hpp"

namespace turf {

Status make_frame_settings(CameraKind kind, FrameSettings* out) noexcept {
  CameraModel camera{};
  if (out == nullptr || (kind != CameraKind::pinhole && kind != CameraKind::thesis) ||
      make_camera_model(kErs1100Camera, kind, &camera) != Status::ok) {
    return Status::invalid_argument;
  }
  out->robot = kErs1100;
  out->camera = camera;
  out->lines = kDefaultLineParams;
  out->foot = kDefaultFootRule;
  out->line_choice = LineChoice::nearest;
  out->read_landmarks = true;
  return Status::ok;
}

}  // namespace turf
