#include "turf/status.hpp"

namespace turf {

const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::ok: return "ok";
    case Status::division_by_zero: return "division_by_zero";
    case Status::overflow: return "overflow";
    case Status::domain_error: return "domain_error";
    case Status::invalid_argument: return "invalid_argument";
    case Status::joint_out_of_range: return "joint_out_of_range";
    case Status::impossible_posture: return "impossible_posture";
    case Status::unknown_posture: return "unknown_posture";
    case Status::outside_image: return "outside_image";
    case Status::camera_below_ground: return "camera_below_ground";
    case Status::ray_parallel: return "ray_parallel";
    case Status::behind_camera: return "behind_camera";
    case Status::looking_backwards: return "looking_backwards";
    case Status::camera_vertical: return "camera_vertical";
    case Status::bad_frame_header: return "bad_frame_header";
    case Status::wrong_frame_size: return "wrong_frame_size";
    case Status::truncated_frame: return "truncated_frame";
    case Status::no_segment: return "no_segment";
    case Status::out_of_range: return "out_of_range";
    case Status::degenerate_segment: return "degenerate_segment";
    case Status::clipped_by_border: return "clipped_by_border";
    case Status::too_few_pixels: return "too_few_pixels";
    case Status::bands_disagree: return "bands_disagree";
    case Status::too_short: return "too_short";
  }
  return "unknown_status";
}

}  // namespace turf
