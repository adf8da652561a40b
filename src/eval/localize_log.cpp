// The log that `turf localize` reads (localize_log.hpp).
#include "eval/localize_log.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "host/camera_state.hpp"
#include "turf/field.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

using host::Json;
using host::millimetres_to_q4;

bool bad(Problem* p, const char* status, const std::string& error) {
  p->status = status;
  p->error = error;
  return false;
}

namespace {

std::string quoted(const char* key) { return std::string("\"") + key + "\""; }

// The object has exactly these members (parse_json already refuses duplicates).
bool check_members(const Json& obj, const std::string& where, std::initializer_list<const char*> names,
                   Problem* p) {
  if (!obj.is_object()) return bad(p, "bad_line", where + " must be an object");
  for (const auto& m : obj.items()) {
    bool known = false;
    for (const char* n : names) known = known || m.key() == n;
    if (!known) return bad(p, "bad_line", where + ": unknown member " + host::dump_json(m.key()));
  }
  for (const char* n : names) {
    if (host::member(obj, n) == nullptr) return bad(p, "bad_line", where + ": no " + quoted(n));
  }
  return true;
}

bool number_member(const Json& obj, const std::string& where, const char* key, double* out, Problem* p) {
  if (!host::number_member(obj, key, out)) return bad(p, "bad_line", where + ": " + quoted(key) + " must be a number");
  return true;
}

// mm to mm_q4 (1/16 mm, rounded to nearest, ties up), within +-limit_mm.
bool mm_member(const Json& obj, const std::string& where, const char* key, double limit_mm, mm_q4* out,
               Problem* p) {
  double v = 0;
  if (!number_member(obj, where, key, &v, p)) return false;
  if (!millimetres_to_q4(v, out) || *out < -limit_mm * kMmOne || *out > limit_mm * kMmOne) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", limit_mm);
    return bad(p, "invalid_argument", where + ": " + quoted(key) + " must be within +-" + buf + " mm");
  }
  return true;
}

// Degrees to q16 degrees (rounded to nearest, ties up), |deg| < 32768.
bool deg_member(const Json& obj, const std::string& where, const char* key, std::int32_t* out, Problem* p) {
  double v = 0;
  if (!number_member(obj, where, key, &v, p)) return false;
  if (std::fabs(v) >= 32768.0) {
    return bad(p, "invalid_argument", where + ": " + quoted(key) + " must be below 32768 deg in magnitude");
  }
  *out = static_cast<std::int32_t>(std::floor(v * 65536.0 + 0.5));
  return true;
}

bool angle_member(const Json& obj, const std::string& where, const char* key, Angle* out, Problem* p) {
  std::int32_t q16 = 0;
  if (!deg_member(obj, where, key, &q16, p)) return false;
  *out = angle_from_deg_q16(q16);
  return true;
}

std::string landmark_names() {
  std::string names;
  for (const Landmark& l : kLandmarks) names += std::string(names.empty() ? "" : ", ") + l.name;
  return names;
}

bool parse_observation(const Json& o, const std::string& w, StepReadings* r, Problem* p) {
  if (!o.is_object()) return bad(p, "bad_line", w + " must be an object");
  const Json* type = host::member(o, "type");
  if (type == nullptr || !type->is_string()) {
    return bad(p, "bad_line", w + ": \"type\" must be \"wall\", \"line\", \"unknown\" or \"landmark\"");
  }
  const std::string t = type->get<std::string>();
  if (t == "wall" || t == "line" || t == "unknown") {
    if (!check_members(o, w, {"type", "lambda_mm", "zeta_deg"}, p)) return false;
    if (r->line_count == kMaxReadings) {
      return bad(p, "bad_line", "more than " + std::to_string(kMaxReadings) + " wall/line observations");
    }
    LineReading& l = r->lines[r->line_count];
    enum_from_name(t.c_str(), &l.kind);
    double lambda = 0;
    if (!number_member(o, w, "lambda_mm", &lambda, p)) return false;
    if (!millimetres_to_q4(lambda, &l.lambda) || l.lambda < 0) {
      return bad(p, "invalid_argument", w + ": \"lambda_mm\" must be >= 0 (and below 134 km)");
    }
    if (!angle_member(o, w, "zeta_deg", &l.zeta, p)) return false;
    ++r->line_count;
    return true;
  }
  if (t == "landmark") {
    if (!check_members(o, w, {"type", "name", "distance_mm", "bearing_deg"}, p)) return false;
    if (r->landmark_count == kMaxReadings) {
      return bad(p, "bad_line", "more than " + std::to_string(kMaxReadings) + " landmark observations");
    }
    LandmarkReading& l = r->landmarks[r->landmark_count];
    const Json& name = *host::member(o, "name");
    if (!name.is_string()) return bad(p, "bad_line", w + ": \"name\" must be a string");
    l.landmark = -1;
    for (int k = 0; k < kLandmarkCount; ++k) {
      if (name.get<std::string>() == kLandmarks[k].name) l.landmark = k;
    }
    if (l.landmark < 0) {
      return bad(p, "unknown_landmark", w + ": no landmark " + host::dump_json(name) + " (" + landmark_names() + ")");
    }
    double distance = 0;
    if (!number_member(o, w, "distance_mm", &distance, p)) return false;
    if (!millimetres_to_q4(distance, &l.distance) || l.distance <= 0) {
      return bad(p, "invalid_argument",
                 w + ": \"distance_mm\" must be > 0 (at least 1/32 mm) and below 134 km");
    }
    if (!angle_member(o, w, "bearing_deg", &l.bearing, p)) return false;
    ++r->landmark_count;
    return true;
  }
  return bad(p, "bad_line", w + ": unknown type " + host::dump_json(t) +
                                " (\"wall\", \"line\", \"unknown\" or \"landmark\")");
}

}  // namespace

bool parse_init(const Json& line, Init* out, Problem* p) {
  if (!check_members(line, "the line", {"init"}, p)) return false;
  const Json& init = *host::member(line, "init");
  const std::string w = "init";
  if (!check_members(init, w, {"x_mm", "y_mm", "theta_deg", "sd_mm", "sd_deg"}, p)) return false;
  if (!mm_member(init, w, "x_mm", 10000, &out->mean.x, p) || !mm_member(init, w, "y_mm", 10000, &out->mean.y, p) ||
      !angle_member(init, w, "theta_deg", &out->mean.theta, p) || !mm_member(init, w, "sd_mm", 2000, &out->sd_mm, p) ||
      !deg_member(init, w, "sd_deg", &out->sd_deg_q16, p)) {
    return false;
  }
  if (out->sd_mm < 0) return bad(p, "invalid_argument", "init: \"sd_mm\" must be in [0, 2000] mm");
  if (out->sd_deg_q16 < 0 || out->sd_deg_q16 > 180 * kQ16One) {
    return bad(p, "invalid_argument", "init: \"sd_deg\" must be in [0, 180] deg");
  }
  return true;
}

bool parse_step(const Json& line, Odometry* odometry, StepReadings* readings, Problem* p) {
  if (!check_members(line, "the line", {"odometry", "observations"}, p)) return false;
  const Json& odo = *host::member(line, "odometry");
  const std::string w = "odometry";
  if (!check_members(odo, w, {"dx_mm", "dy_mm", "dtheta_deg"}, p)) return false;
  std::int32_t dtheta_q16 = 0;
  if (!mm_member(odo, w, "dx_mm", 1000, &odometry->dx, p) || !mm_member(odo, w, "dy_mm", 1000, &odometry->dy, p) ||
      !deg_member(odo, w, "dtheta_deg", &dtheta_q16, p)) {
    return false;
  }
  if (dtheta_q16 < -180 * kQ16One || dtheta_q16 > 180 * kQ16One) {
    return bad(p, "invalid_argument", "odometry: \"dtheta_deg\" must be within +-180 deg");
  }
  odometry->dtheta = angle_from_deg_q16(dtheta_q16);
  const Json& obs = *host::member(line, "observations");
  if (!obs.is_array()) return bad(p, "bad_line", "\"observations\" must be an array");
  *readings = StepReadings{};
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!parse_observation(obs[i], "observations[" + std::to_string(i) + "]", readings, p)) return false;
  }
  return true;
}

bool is_init_line(const Json& line) { return host::member(line, "init") != nullptr; }

}  // namespace eval
}  // namespace turf
