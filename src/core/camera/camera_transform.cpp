// Thesis sec. 3.4: rTc = robotTbody * bodyTcam (eq. 3.4.1, 3.4.12).
#include <cstdint>

#include "turf/camera.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// a0 b0 + a1 b1 + a2 b2 with a in q30, summed exactly in 64 bits, rounded once.
// |sum| < 3 * 2^61 for |a|, |b| <= 2^31: no overflow.
constexpr std::int32_t dot3(const q30 (&a)[3], std::int32_t b0, std::int32_t b1, std::int32_t b2) noexcept {
  return static_cast<std::int32_t>(
      round_shift(std::int64_t{a[0]} * b0 + std::int64_t{a[1]} * b1 + std::int64_t{a[2]} * b2, kQ30Shift));
}

bool within(Angle a, std::int32_t min_deg, std::int32_t max_deg) noexcept {
  const std::int32_t v = a.signed_bam();
  return v >= angle_from_deg(min_deg).signed_bam() && v <= angle_from_deg(max_deg).signed_bam();
}

// robotTbody's rotation (eq. 3.4.12), columns e_bx, e_by, e_bz (3.4.9-3.4.11).
Status body_rotation(const RobotConstants& robot, const LegHeights& legs, q30 (&r)[3][3]) noexcept {
  // alpha = (h1 - h2) / W1, beta = (h1 - h3) / W2 (eq. 3.4.5-3.4.6): mm_q4
  // over mm_q16, times 2^12 to mm_q16 over mm_q16, in q30.
  const std::int64_t to_q46 = std::int64_t{1} << (kQ30Shift + kMm16Shift - kMmShift);
  q30 alpha = 0, beta = 0;
  if (div64_round((legs.h1 - legs.h2) * to_q46, robot.w1, &alpha) != Status::ok ||
      div64_round((legs.h1 - legs.h3) * to_q46, robot.w2, &beta) != Status::ok) {
    return Status::impossible_posture;  // |alpha| or |beta| >= 2
  }
  // s1 = sqrt(1 - alpha^2), s2 = sqrt(1 - alpha^2 - beta^2), from q60 values.
  const std::int64_t one_q60 = std::int64_t{1} << 60;
  const std::int64_t alpha2 = std::int64_t{alpha} * alpha, beta2 = std::int64_t{beta} * beta;
  if (alpha2 + beta2 >= one_q60) return Status::impossible_posture;
  const auto s1 = static_cast<q30>(isqrt64(static_cast<std::uint64_t>(one_q60 - alpha2)));
  const auto s2 = static_cast<q30>(isqrt64(static_cast<std::uint64_t>(one_q60 - alpha2 - beta2)));
  if (s2 == 0) return Status::impossible_posture;
  // s1 >= s2 > 0, and |beta| < s1, so every quotient below is at most 1 in
  // magnitude: the divisions cannot fail.
  q30 ab_s1 = 0, as2_s1 = 0, s2_s1 = 0, b_s1 = 0;
  (void)div64_round(std::int64_t{alpha} * beta, s1, &ab_s1);
  (void)div64_round(std::int64_t{alpha} * s2, s1, &as2_s1);
  (void)div64_round(std::int64_t{s2} * kQ30One, s1, &s2_s1);
  (void)div64_round(std::int64_t{beta} * kQ30One, s1, &b_s1);
  r[0][0] = ab_s1;  r[0][1] = -s1;   r[0][2] = as2_s1;
  r[1][0] = s2_s1;  r[1][1] = 0;     r[1][2] = -b_s1;
  r[2][0] = beta;   r[2][1] = alpha; r[2][2] = s2;
  return Status::ok;
}

}  // namespace

Status camera_transform(const RobotConstants& robot, const HeadAngles& head, const LegHeights& legs,
                        CameraTransform* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  if (!within(head.tilt, robot.tilt_min_deg, robot.tilt_max_deg) ||
      !within(head.pan, robot.pan_min_deg, robot.pan_max_deg) ||
      !within(head.roll, robot.roll_min_deg, robot.roll_max_deg)) {
    return Status::joint_out_of_range;
  }
  const mm_q4 heights[3] = {legs.h1, legs.h2, legs.h3};
  for (mm_q4 h : heights) {
    if (h <= 0 || h > robot.leg_max) return Status::invalid_argument;
  }
  q30 body[3][3];
  const Status s = body_rotation(robot, legs, body);
  if (s != Status::ok) return s;

  // bodyTcam = Rot_y(tilt) Trans(l4, 0, l3) * Rot_z(pan) Trans(0, 0, l2) * Rot_x(roll) Trans(l1, 0, 0)
  // (eq. 3.4.1). Rotation: Rt Rp Rr; position: Rt (Rp (l1, 0, 0) + (0, 0, l2)) + (l4, 0, l3).
  const SinCos t = sincos_q30(head.tilt), p = sincos_q30(head.pan), r = sincos_q30(head.roll);
  const q30 tp[3][3] = {{mul_q30(t.cos, p.cos), -mul_q30(t.cos, p.sin), -t.sin},
                        {p.sin, p.cos, 0},
                        {mul_q30(t.sin, p.cos), -mul_q30(t.sin, p.sin), t.cos}};
  q30 cam[3][3];
  for (int i = 0; i < 3; ++i) {
    cam[i][0] = tp[i][0];
    cam[i][1] = static_cast<q30>(round_shift(std::int64_t{r.cos} * tp[i][1] + std::int64_t{r.sin} * tp[i][2], 30));
    cam[i][2] = static_cast<q30>(round_shift(std::int64_t{r.cos} * tp[i][2] - std::int64_t{r.sin} * tp[i][1], 30));
  }
  const mm_q16 v0 = mul_q30(p.cos, robot.l1), v1 = mul_q30(p.sin, robot.l1);
  const mm_q16 pos[3] = {
      static_cast<mm_q16>(round_shift(std::int64_t{t.cos} * v0 - std::int64_t{t.sin} * robot.l2, 30)) + robot.l4,
      v1,
      static_cast<mm_q16>(round_shift(std::int64_t{t.sin} * v0 + std::int64_t{t.cos} * robot.l2, 30)) + robot.l3};

  // rTc = robotTbody * bodyTcam; the body's origin is (0, 0, (h1 + h2) / 2).
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out->r[i][j] = dot3(body[i], cam[0][j], cam[1][j], cam[2][j]);
    out->t[i] = dot3(body[i], pos[0], pos[1], pos[2]);
  }
  out->t[2] += (legs.h1 + legs.h2) * (1 << (kMm16Shift - kMmShift - 1));
  return Status::ok;
}

}  // namespace turf
