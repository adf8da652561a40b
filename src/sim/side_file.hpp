// The side file of a rendered frame (docs/formats.md): the camera state as
// the robot reads it, the camera model, the seed, the render settings and
// the ground truth, as JSON (host only).
#ifndef TURF_SIM_SIDE_FILE_HPP
#define TURF_SIM_SIDE_FILE_HPP

#include "host/json.hpp"
#include "sim/render.hpp"

namespace turf {
namespace sim {

host::Json camera_state_json(const CameraState& state);
host::Json settings_json(const RenderSettings& settings);
host::Json truth_json(const Truth& truth);
host::Json sidecar_json(const RenderRequest& request, const Truth& truth);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_SIDE_FILE_HPP
