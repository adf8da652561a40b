#include "host/camera_state.hpp"

#include <cmath>
#include <cstdint>

namespace turf {
namespace host {

namespace {

bool round_to_int32(double v, std::int32_t* out) {
  if (!std::isfinite(v)) return false;
  const double r = std::floor(v + 0.5);  // the library's rounding rule
  if (r < -2147483648.0 || r > 2147483647.0) return false;
  *out = static_cast<std::int32_t>(r);
  return true;
}

}  // namespace

bool degrees_to_q16(double deg, std::int32_t* out) {
  return std::isfinite(deg) && std::fabs(deg) < 32768.0 && round_to_int32(deg * 65536.0, out);
}

bool degrees_to_angle(double deg, Angle* out) {
  std::int32_t q16 = 0;
  if (!degrees_to_q16(deg, &q16)) return false;
  *out = angle_from_deg_q16(q16);
  return true;
}

bool pixels_to_subpx(double px, subpx_q8* out) { return round_to_int32(px * kSubpxOne, out); }

bool millimetres_to_q4(double mm, mm_q4* out) { return round_to_int32(mm * kMmOne, out); }

bool to_core_camera(const CameraState& s, HeadAngles* head, LegHeights* legs, const char** error) {
  if (!degrees_to_angle(s.tilt_deg, &head->tilt) || !degrees_to_angle(s.pan_deg, &head->pan) ||
      !degrees_to_angle(s.roll_deg, &head->roll)) {
    *error = "head angles must be below 32768 deg in magnitude";
    return false;
  }
  if (!millimetres_to_q4(s.legs_mm[0], &legs->h1) || !millimetres_to_q4(s.legs_mm[1], &legs->h2) ||
      !millimetres_to_q4(s.legs_mm[2], &legs->h3)) {
    *error = "leg heights out of range";
    return false;
  }
  return true;
}

// (A conversion that fails writes nothing: the zero stays.)
HeadAngles head_angles(const CameraState& s) {
  HeadAngles head{};
  (void)degrees_to_angle(s.tilt_deg, &head.tilt);
  (void)degrees_to_angle(s.pan_deg, &head.pan);
  (void)degrees_to_angle(s.roll_deg, &head.roll);
  return head;
}

LegHeights leg_heights(const CameraState& s) {
  LegHeights legs{};
  (void)millimetres_to_q4(s.legs_mm[0], &legs.h1);
  (void)millimetres_to_q4(s.legs_mm[1], &legs.h2);
  (void)millimetres_to_q4(s.legs_mm[2], &legs.h3);
  return legs;
}

}  // namespace host
}  // namespace turf
