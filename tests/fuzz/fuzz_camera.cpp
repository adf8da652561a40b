// Fuzz target: the camera chain (camera.hpp) from raw integers:
// make_camera_model, camera_transform, ground_point, image_tilt.
// Properties: every status is one the function documents; a failed call
// leaves its output untouched; the transform, the tilt and the ground point
// agree with the double reference (src/reference/camera_geometry) on every
// status (the ground point's except where the core's rounding decides it:
// statuses_within_rounding, fuzz finding 19), and where both succeed to the
// test suite's bounds: 0.01 deg for the tilt (away from a vertical optical
// axis; below), 0.1 mm for a field point within 3 m, plus
// ground_point_far_error_mm beyond it (the ERS-1100's constants only).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"

namespace {

// Where ground_point's status may differ from the reference's (finding 19:
// D = 4.96e-8, 53 units of 2^-30, behind the lens in the reference and in
// front, 1,700 km away, in the core, from a raw head state): the core
// holds t31..t33 in q30 and the ray (1, u, v) in q30, so its D = t31 + t32 u +
// t33 v (eq. 3.5.4) is within e = (3 m + 2) 2^-30 of the exact one, with m
// the entries' largest error in units of 2^-30 (|u|, |v| < 1 for the
// ERS-1100, below 2 for any model make_camera_model takes). Within e of 0
// the ray may be parallel, behind or in front in either; where x_c = -t34 / D
// is within that relative error of the 8.4 km limit, overflow or not in
// either; t34 within 2^-16 mm (its q16) of 0, below the ground or not.
bool statuses_within_rounding(turf::Status core, turf::Status exact_status, const turf::CameraTransform& t,
                              const turf::ref::Transform& exact, const turf::CameraConstants& constants,
                              turf::CameraKind kind, turf::subpx_q8 x, turf::subpx_q8 y) {
  using turf::Status;
  const auto ray_status = [](Status s) {
    return s == Status::ok || s == Status::ray_parallel || s == Status::behind_camera || s == Status::overflow;
  };
  const double t34 = exact.t[2][3];
  if ((core == Status::camera_below_ground || exact_status == Status::camera_below_ground) &&
      std::fabs(t34) <= 0x1p-16) {
    return true;
  }
  if (!ray_status(core) || !ray_status(exact_status)) return false;
  double m = 0;
  for (int a = 0; a < 3; ++a) m = std::fmax(m, std::fabs(t.r[2][a] - exact.t[2][a] * 0x1p30));
  const double e = (3 * (m + 1) + 2) * 0x1p-30;
  double u = 0, v = 0;
  turf::ref::camera_ray(constants, kind, x / 256.0, y / 256.0, &u, &v);
  const double d = exact.t[2][0] + exact.t[2][1] * u + exact.t[2][2] * v;
  if (std::fabs(d) <= e) return true;
  const double xc = -t34 / d, limit = 2147483648.0 / 256.0;  // x_c in mm, the core's 1/256 mm range
  return std::fabs(xc - limit) <= std::fabs(xc) * (e / std::fabs(d) + 1e-9);
}

// Image points, inside the image and a little beyond: ground_point's
// statuses against the reference's, and its field point against the reference's.
void check_ground_points(turf::fuzz::Input* input, const turf::CameraTransform& t, const turf::CameraModel& model,
                         const turf::ref::Transform& exact, const turf::CameraConstants& constants,
                         turf::CameraKind kind, bool ers1100) {
  using namespace turf;
  using fuzz::is_one_of;
  fuzz::Input& in = *input;
  for (int k = 0; k < 4 && in.left() > 0; ++k) {
    const subpx_q8 x = in.in(-512, 88 * 256 + 512), y = in.in(-512, 60 * 256 + 512);
    GroundPoint g{0x11111111, 0x22222222};
    const Status gs = ground_point(t, model, x, y, &g);
    FUZZ_CHECK(is_one_of(gs, {Status::ok, Status::outside_image, Status::camera_below_ground, Status::ray_parallel,
                              Status::behind_camera, Status::overflow}));
    double gx = 0, gy = 0;
    const Status gr = ref::ground_point(exact, constants, kind, x / 256.0, y / 256.0, &gx, &gy);
    FUZZ_CHECK(gs == gr || statuses_within_rounding(gs, gr, t, exact, constants, kind, x, y));
    if (gs != Status::ok) {
      FUZZ_CHECK(g.x == 0x11111111 && g.y == 0x22222222);
      continue;
    }
    // Beyond 3 m the error grows as r^2 (finding 7 of docs/reliability.md), by
    // a bound derived for the ERS-1100's field of view only, from t31..t33
    // within 16 * 2^-30 of the exact values; the bound is linear in that error,
    // so where the fuzzer's raw state makes them farther off it scales with
    // the largest (finding 13).
    const double range = std::hypot(gx, gy);
    double premise = 16.0;
    for (int a = 0; a < 3; ++a) premise = std::fmax(premise, std::fabs(t.r[2][a] - exact.t[2][a] * 0x1p30));
    if (gr == Status::ok && (range <= 3000.0 || ers1100)) {
      FUZZ_CHECK(std::hypot(g.x / 16.0 - gx, g.y / 16.0 - gy) <=
                 0.1 + ref::ground_point_far_error_mm(range, exact.t[2][3]) * premise / 16.0);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  using fuzz::is_one_of;
  fuzz::Input in(data, size);

  // The model: the ERS-1100's constants most of the time, raw ones otherwise.
  CameraConstants constants = kErs1100Camera;
  const CameraKind kind = static_cast<CameraKind>(in.u8() % 3);  // 2: a kind with no name
  const bool ers1100 = in.u8() < 200;
  if (!ers1100) constants = CameraConstants{in.i32(), in.i32(), in.i32(), in.i32()};
  CameraModel model{}, sentinel{};
  std::memset(&model, 0x5A, sizeof model);
  std::memset(&sentinel, 0x5A, sizeof sentinel);
  const Status m = make_camera_model(constants, kind, &model);
  FUZZ_CHECK(is_one_of(m, {Status::ok, Status::invalid_argument}));
  FUZZ_CHECK(m == Status::ok || std::memcmp(&model, &sentinel, sizeof model) == 0);
  FUZZ_CHECK(kind != static_cast<CameraKind>(2) || m == Status::invalid_argument);
  if (m != Status::ok) return 0;

  // The camera: head angles anywhere (degrees in q16), legs anywhere.
  const HeadAngles head = head_angles_from_deg_q16(in.in(-90 * 65536, 90 * 65536), in.in(-120 * 65536, 120 * 65536),
                                                   in.in(-45 * 65536, 45 * 65536));
  const LegHeights legs{in.in(1, 200 * 16), in.in(1, 200 * 16), in.in(1, 200 * 16)};
  CameraTransform t{}, t_sentinel{};
  std::memset(&t, 0x77, sizeof t);
  std::memset(&t_sentinel, 0x77, sizeof t_sentinel);
  const Status s = camera_transform(kErs1100, head, legs, &t);
  FUZZ_CHECK(is_one_of(s, {Status::ok, Status::joint_out_of_range, Status::invalid_argument, Status::impossible_posture}));
  ref::Transform exact{};
  const Status s_ref = ref::camera_transform(kErs1100, head, legs, &exact);
  FUZZ_CHECK(s == s_ref);
  if (s != Status::ok) {
    FUZZ_CHECK(std::memcmp(&t, &t_sentinel, sizeof t) == 0);
    return 0;
  }

  Angle phi{0x12345678u};
  double phi_ref = 0;
  const Status p = image_tilt(t, &phi);
  FUZZ_CHECK(is_one_of(p, {Status::ok, Status::looking_backwards, Status::camera_vertical}));
  FUZZ_CHECK(p == ref::image_tilt(exact, &phi_ref));
  if (p == Status::ok) {
    double d = angle_to_deg_q16(phi) / 65536.0 - phi_ref;
    while (d > 180) d -= 360;
    while (d < -180) d += 360;
    // phi is the direction of a vector of length n = |(t11, t21)| (the optical
    // axis's distance from the vertical) built from q30 entries: an error of
    // a few 2^-30 in them turns phi by about that over n. The suite's 0.01 deg
    // holds where n >= 2^-13; nearer the vertical, 2^-24 / n radians
    // (a fuzz finding: docs/reliability.md).
    const double n = std::hypot(exact.t[0][0], exact.t[1][0]);
    FUZZ_CHECK(std::fabs(d) <= (n >= 0x1p-13 ? 0.01 : 0x1p-24 / n * 180.0 / 3.14159265358979));
  } else {
    FUZZ_CHECK(phi.bam == 0x12345678u);
  }

  check_ground_points(&in, t, model, exact, constants, kind, ers1100);
  FUZZ_CHECK(image_tilt(t, nullptr) == Status::invalid_argument);
  return 0;
}
