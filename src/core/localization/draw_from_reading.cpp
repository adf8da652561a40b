// Samples drawn from a reading (thesis sec. 4.2's reset; Lenser & Veloso's
// sensor-based sampling): poses that would have made the reading, inside the
// field, with the reading's noise.
#include <cstdint>

#include "core/numerics/grid_trig.hpp"
#include "draw_kernel.hpp"
#include "line_kernel.hpp"
#include "random_kernel.hpp"
#include "turf/field.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {

namespace {

// round(n * sd / 4096): a q12 deviate in sd's units. Every sd fits 31 bits
// (a landmark distance's at most the read distance, an int32; a wall/line
// distance's and any angle's below 2^30), so the product is one 32 x 32
// multiply.
std::int64_t scaled(q12 n, std::int32_t sd) noexcept { return round_shift(std::int64_t{n} * sd, kQ12Shift); }

// a + round(t (b - a) / 2^32) for t a q32 fraction: a point of a segment.
mm_q4 along(mm_q4 a, mm_q4 b, std::uint32_t t) noexcept {
  return a + static_cast<mm_q4>(round_shift((std::int64_t{b} - a) * t, 32));
}

}  // namespace

namespace draw_kernel {

Status draw_line(const LineDraw& draw, std::int32_t attempts, Rng* rng, Pose* out) noexcept {
  const LineReading& reading = draw.reading;
  const likelihood::LineSigma& sigma = draw.sigma;
  const std::int32_t first = draw.first, count = draw.count;
  for (std::int32_t a = 0; a < attempts; ++a) {
    // The draws, in this order: the line, the point on it, the side (painted
    // lines only), then one output for the noise of lambda and of zeta
    // (step_noise's n_x and n_y).
    const std::int32_t j = first + static_cast<std::int32_t>(rng_below(rng, static_cast<std::uint32_t>(count)));
    const SrlLine& line = kSrlLines.line[j];
    const std::uint32_t t = rng_next(rng);
    const mm_q4 px = along(line.from_x, line.to_x, t), py = along(line.from_y, line.to_y, t);
    // Below the line (u < rho) is the field's centre's side of a wall (rho != 0 for every wall).
    const bool below = j < line_kernel::kWallCount ? line.rho > 0 : (rng_next(rng) >> 31) != 0;
    const StepNoise n = random_kernel::step_noise(rng);
    std::int64_t lambda = reading.lambda + scaled(n.n_x, sigma.lambda_q4);
    if (lambda < 0) lambda = 0;
    if (lambda > kPoseLimit) lambda = kPoseLimit;
    const Angle zeta = reading.zeta + Angle{static_cast<std::uint32_t>(scaled(n.n_y, static_cast<std::int32_t>(sigma.zeta_bam)))};
    // u grows along n = (-sin kappa, cos kappa): the robot is lambda against n
    // below the line, along it above; its foot direction kappa +- 90 deg.
    const std::int64_t nx = -std::int64_t{kSrlLines.sin[line.direction]}, ny = kSrlLines.cos[line.direction];
    const std::int64_t side = below ? -1 : 1;
    const auto x = static_cast<mm_q4>(px + side * round_shift(lambda * nx, kQ30Shift));
    const auto y = static_cast<mm_q4>(py + side * round_shift(lambda * ny, kQ30Shift));
    if (!inside_field(x, y)) continue;
    *out = Pose{x, y, (below ? line.foot_if_below : line.foot_if_above) - zeta};  // zeta = foot - theta
    return Status::ok;
  }
  return Status::out_of_range;
}

void landmark_arc(const landmark_kernel::LandmarkContext& c, std::int64_t sigma_d, LandmarkDraw* out) noexcept {
  // In the frame mirrored so that the landmark is at x >= 0, y > 0 (every
  // landmark stands beyond a touch line), the half circle towards the field is
  // -180 .. 0 deg. A point at r in direction phi is inside x <= 1400 only if
  // cos phi <= m / r <= m / r_min (m: the landmark's distance from that end of
  // the field), so |phi| >= acos(m / r_min) when m < r_min; likewise for x >=
  // -1400 at the other end. The arc between the two bounds holds every point
  // a draw can put inside the field, so drawing in it and dropping what falls
  // outside gives the half circle's samples with fewer attempts (the corner
  // landmarks lose about half of it). A draw's distance is within 3.5 sds of
  // the read one (step_noise: 3.29); r_min takes 4.
  const std::int64_t near = c.distance - 4 * sigma_d;  // capped at kPoseLimit (the field is far nearer)
  const std::int64_t r_min = near < kPoseLimit ? near : kPoseLimit;
  const std::int32_t lx = c.x < 0 ? -c.x : c.x;
  constexpr std::int32_t kEnd = kFieldHalfLengthMm * kMmOne;  // inside_field's |x| bound
  const std::int32_t to_end[2] = {kEnd + lx, kEnd - lx};  // the low end (x = -1400), the high
  std::uint32_t cut[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    if (to_end[k] >= r_min) continue;  // no bound from that end
    // acos(m / r) is the angle whose sides are m and sqrt((r - m)(r + m)), the latter in 1/16 of m's
    // units (r <= kPoseLimit < 2^22: below 2^26) so that its root's truncation moves the angle by less
    // than 1e-4 deg.
    const auto r = static_cast<std::uint32_t>(r_min), m = static_cast<std::uint32_t>(to_end[k]);
    const std::uint64_t rest = std::uint64_t{r - m} * (r + m);
    Angle a{};
    (void)atan2_angle(static_cast<std::int32_t>(isqrt64(rest << 8)), to_end[k] * 16, &a);
    cut[k] = a.bam;
  }
  Angle start = kAngleHalfTurn + Angle{cut[0]};  // -180 deg + the low end's cut
  const std::uint32_t span = kAngleHalfTurn.bam - cut[0] - cut[1];  // each cut < 90 deg
  // Back to the field: mirroring x maps phi to 180 deg - phi, mirroring y to -phi (each reverses the arc).
  if (c.x < 0) start = kAngleHalfTurn - start - Angle{span};
  if (c.y < 0) start = Angle{0} - start - Angle{span};
  out->arc_start = start;
  out->arc_span = span;
}

Status draw_landmark(const LandmarkDraw& draw, std::int32_t attempts, Rng* rng, Pose* out) noexcept {
  const landmark_kernel::LandmarkContext& c = draw.context;
  const auto sigma_d = static_cast<std::int32_t>(draw.sigma_distance), sigma_b = static_cast<std::int32_t>(draw.sigma_bearing);
  for (std::int32_t a = 0; a < attempts; ++a) {
    // The draws: the direction from the landmark (uniform over the arc that
    // can reach the field, landmark_arc), then one output for the noise of
    // the distance and of the bearing (step_noise's n_x and n_y).
    const auto along = static_cast<std::uint32_t>((std::uint64_t{random_kernel::next(rng)} * draw.arc_span) >> 32);
    const Angle from_landmark = draw.arc_start + Angle{along};
    const StepNoise n = random_kernel::step_noise(rng);
    std::int64_t d = c.distance + scaled(n.n_x, sigma_d);
    if (d < 0) d = 0;
    if (d > kLandmarkDrawReach) d = kLandmarkDrawReach;  // beyond it no point is inside the field
    const Angle bearing = c.bearing + Angle{static_cast<std::uint32_t>(scaled(n.n_y, sigma_b))};
    // The point on the grid of predict's rotations (grid_trig: the nearest of
    // 2,048 directions, q12): at most 5.1 mm across at 3.3 m, the farthest a
    // field point is from a landmark, against the bearing noise's 115 mm.
    const grid_trig::SinCosQ12 sc = grid_trig::sincos(from_landmark);
    const auto dq = static_cast<std::int32_t>(d);  // <= 2^17: the products fit 32 bits
    const mm_q4 x = c.x + round_shift32(dq * sc.cos, kQ12Shift);
    const mm_q4 y = c.y + round_shift32(dq * sc.sin, kQ12Shift);
    if (!inside_field(x, y)) continue;
    // The landmark is seen in the direction from_landmark + 180 deg = theta + bearing.
    *out = Pose{x, y, from_landmark + kAngleHalfTurn - bearing};
    return Status::ok;
  }
  return Status::out_of_range;
}

}  // namespace draw_kernel

Status draw_from_line(const LineReading& reading, std::int32_t attempts, Rng* rng, Pose* out) noexcept {
  draw_kernel::LineDraw draw{};
  if (rng == nullptr || out == nullptr || attempts < 1 || attempts > kMaxDrawAttempts ||
      !draw_kernel::prepare_line(reading, &draw)) {
    return Status::invalid_argument;
  }
  return draw_kernel::draw_line(draw, attempts, rng, out);
}

Status draw_from_landmark(const LandmarkReading& reading, const FilterParams& params, std::int32_t attempts,
                          Rng* rng, Pose* out) noexcept {
  draw_kernel::LandmarkDraw draw;  // filled by prepare_landmark (no zero-fill: no memset in the core)
  if (rng == nullptr || out == nullptr || attempts < 1 || attempts > kMaxDrawAttempts ||
      check_filter_params(params) != Status::ok || !draw_kernel::prepare_landmark(reading, params, &draw)) {
    return Status::invalid_argument;
  }
  return draw_kernel::draw_landmark(draw, attempts, rng, out);
}

}  // namespace turf
