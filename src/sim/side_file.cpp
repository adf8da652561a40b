#include "sim/side_file.hpp"

#include "turf/names.hpp"

namespace turf {
namespace sim {

using host::Json;

namespace {

Json pose_json(const FieldPose& p) { return Json{{"x_mm", p.x_mm}, {"y_mm", p.y_mm}, {"theta_deg", p.theta_deg}}; }

// An image point or segment when it is in the image, else null.
template <std::size_t N>
Json pixels_or_null(bool in_image, const std::array<double, N>& px) {
  return in_image ? Json(px) : Json();
}

Json edge_json(const TruthEdge& e) {
  return Json{{"which", e.which},
              {"lambda_mm", e.lambda_mm},
              {"zeta_deg", e.zeta_deg},
              {"segment_px", pixels_or_null(e.in_image, e.segment)},
              {"visible_px", e.visible_px}};
}

Json robot_json(const TruthRobot& r) {
  return Json{{"pose", pose_json(r.pose)},
              {"team", enum_name(r.team)},
              {"contact_field_mm", r.contact_field_mm},
              {"contact_robot_mm", r.contact_robot_mm},
              {"contact_px", pixels_or_null(r.contact_in_image, r.contact_pixel)}};
}

}  // namespace

Json camera_state_json(const CameraState& s) {
  return Json{{"tilt_deg", s.tilt_deg}, {"pan_deg", s.pan_deg}, {"roll_deg", s.roll_deg}, {"legs_mm", s.legs_mm}};
}

Json settings_json(const RenderSettings& s) {
  return Json{{"y_noise", s.y_noise},
              {"uv_noise", s.uv_noise},
              {"cdt_error_rate", s.cdt_error_rate},
              {"leg_error_sd_mm", s.leg_error_sd_mm},
              {"leg_error_max_mm", s.leg_error_max_mm},
              {"head_noise_sd_deg", s.head_noise_sd_deg}};
}

Json truth_json(const Truth& t) {
  Json lines = Json::array();
  for (const TruthLine& l : t.lines) {
    Json edges = Json::array();
    for (const TruthEdge& e : l.edges) edges.push_back(edge_json(e));
    lines.push_back(Json{{"j", l.j}, {"name", l.name}, {"kind", l.kind}, {"edges", std::move(edges)}});
  }
  Json robots = Json::array();
  for (const TruthRobot& r : t.robots) robots.push_back(robot_json(r));
  Json landmarks = Json::array();
  for (const TruthLandmark& l : t.landmarks) landmarks.push_back(Json{{"name", l.name}, {"px", l.pixel}});
  return Json{{"pose", pose_json(t.pose)},
              {"camera", camera_state_json(t.actual)},
              {"lines", std::move(lines)},
              {"robots", std::move(robots)},
              {"landmarks", std::move(landmarks)},
              {"ball_px", pixels_or_null(t.ball_in_image, t.ball_pixel)}};
}

Json sidecar_json(const RenderRequest& req, const Truth& truth) {
  Json j = camera_state_json(req.reading);
  j["camera"] = enum_name(req.settings.camera);
  j["seed"] = req.seed;
  j["settings"] = settings_json(req.settings);
  j["truth"] = truth_json(truth);
  return j;
}

}  // namespace sim
}  // namespace turf
