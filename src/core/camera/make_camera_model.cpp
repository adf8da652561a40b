// Thesis sec. 3.3: the camera model's per-pixel slopes K_u, K_v.
#include <cstdint>

#include "turf/camera.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// K = tan(half_angle or angle) / L, in q36, where 2L = x_m (pinhole: the
// focal length spans half the image) or 2 x_m (as printed: the whole image).
Status slope_q36(std::int32_t fov_deg, std::int32_t pixels, CameraKind kind, std::int32_t* out) {
  const std::int32_t span = pixels - 1;  // x_m: pixel centres 0 .. x_m
  const bool pinhole = kind == CameraKind::pinhole;
  // Half of the field of view (pinhole) or all of it (as printed), in q16 degrees.
  const Angle a = angle_from_deg_q16(pinhole ? fov_deg * (kQ16One / 2) : fov_deg * kQ16One);
  const SinCos sc = sincos_q30(a);
  q30 tan_q30 = 0;
  if (div64_round(std::int64_t{sc.sin} * kQ30One, sc.cos, &tan_q30) != Status::ok) return Status::invalid_argument;
  // K_q36 = tan_q30 * 2^6 / L = tan_q30 * 2^7 / (2L).
  const std::int32_t two_l = pinhole ? span : 2 * span;
  if (div64_round(std::int64_t{tan_q30} * 128, two_l, out) != Status::ok) return Status::invalid_argument;
  return Status::ok;
}

}  // namespace

Status make_camera_model(const CameraConstants& constants, CameraKind kind, CameraModel* out) noexcept {
  if (out == nullptr || (kind != CameraKind::pinhole && kind != CameraKind::thesis)) return Status::invalid_argument;
  if (constants.width < 2 || constants.height < 2 || constants.width > 4096 || constants.height > 4096) {
    return Status::invalid_argument;
  }
  if (constants.h_fov_deg <= 0 || constants.h_fov_deg >= 120 || constants.v_fov_deg <= 0 ||
      constants.v_fov_deg >= 120) {
    return Status::invalid_argument;
  }
  CameraModel m{};
  m.kind = kind;
  m.width = constants.width;
  m.height = constants.height;
  m.cx = (constants.width - 1) * (kSubpxOne / 2);
  m.cy = (constants.height - 1) * (kSubpxOne / 2);
  const Status su = slope_q36(constants.h_fov_deg, constants.width, kind, &m.ku_q36);
  if (su != Status::ok) return su;
  const Status sv = slope_q36(constants.v_fov_deg, constants.height, kind, &m.kv_q36);
  if (sv != Status::ok) return sv;
  *out = m;
  return Status::ok;
}

}  // namespace turf
