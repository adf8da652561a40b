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
  // A tangent of 2 or more does not fit q30; one <= 0 (cos <= 0: the printed
  // variant's whole angle of 90 deg or more; sin > 0 below 120 deg) would
  // mirror the image.
  if (sc.cos <= 0 || div64_round(std::int64_t{sc.sin} * kQ30One, sc.cos, &tan_q30) != Status::ok) {
    return Status::invalid_argument;
  }
  // K_q36 = tan_q30 * 2^6 / L = tan_q30 * 2^7 / (2L).
  const std::int32_t two_l = pinhole ? span : 2 * span;
  if (div64_round(std::int64_t{tan_q30} * 128, two_l, out) != Status::ok) return Status::invalid_argument;
  return Status::ok;
}

// Whether the ray (1, u, v) to the image's far corner (the pixel union's
// edge, half a pixel beyond the last centre: eq. 3.3.3-3.3.4) is shorter than
// 1.984 (|.|^2 < 4 - 1/16). The ground point holds u, v and the ray's
// coordinates in Sigma_robot, rotation rows times the ray, in q30 (|.| < 2):
// a wider camera would wrap them (fuzz finding 16, docs/reliability.md).
bool corner_ray_fits_q30(const CameraModel& m) {
  constexpr subpx_q8 kHalfPixel = kSubpxOne / 2;
  // u, v at the corner in q15 (q8 pixels times q36 slopes, to q15): below 2^16 where they fit.
  const std::int64_t u = std::int64_t{m.cx + kHalfPixel} * m.ku_q36 >> 29;
  const std::int64_t v = std::int64_t{m.cy + kHalfPixel} * m.kv_q36 >> 29;
  constexpr std::int64_t kTwoQ15 = std::int64_t{2} << 15;
  if (u >= kTwoQ15 || v >= kTwoQ15) return false;
  const auto u15 = static_cast<std::uint32_t>(u), v15 = static_cast<std::uint32_t>(v);
  const std::uint64_t norm_sq_q30 = (std::uint64_t{1} << 30) + std::uint64_t{u15} * u15 + std::uint64_t{v15} * v15;
  return norm_sq_q30 < (std::uint64_t{63} << 26);  // 4 - 1/16 in q30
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
  if (!corner_ray_fits_q30(m)) return Status::invalid_argument;
  *out = m;
  return Status::ok;
}

}  // namespace turf
