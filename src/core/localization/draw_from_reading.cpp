// Samples drawn from a reading (thesis sec. 4.2's reset; Lenser & Veloso's
// sensor-based sampling): poses that would have made the reading, inside the
// field, with the reading's noise.
#include <cstdint>

#include "core/numerics/fine_trig.hpp"
#include "draw_kernel.hpp"
#include "line_kernel.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {

namespace {

// round(n * sd / 4096): a q12 deviate in sd's units.
std::int64_t scaled(q12 n, std::int64_t sd) noexcept { return round_shift(n * sd, kQ12Shift); }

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
    // lines only), the noise of lambda, the noise of zeta.
    const std::int32_t j = first + static_cast<std::int32_t>(rng_below(rng, static_cast<std::uint32_t>(count)));
    const SrlLine& line = kSrlLines.line[j];
    const std::uint32_t t = rng_next(rng);
    const mm_q4 px = along(line.from_x, line.to_x, t), py = along(line.from_y, line.to_y, t);
    // Below the line (u < rho) is the field's centre's side of a wall (rho != 0 for every wall).
    const bool below = j < line_kernel::kWallCount ? line.rho > 0 : (rng_next(rng) >> 31) != 0;
    std::int64_t lambda = reading.lambda + scaled(gauss_q12(rng), sigma.lambda_q4);
    if (lambda < 0) lambda = 0;
    if (lambda > kPoseLimit) lambda = kPoseLimit;
    const Angle zeta = reading.zeta + Angle{static_cast<std::uint32_t>(scaled(gauss_q12(rng), sigma.zeta_bam))};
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

Status draw_landmark(const LandmarkDraw& draw, std::int32_t attempts, Rng* rng, Pose* out) noexcept {
  const landmark_kernel::LandmarkContext& c = draw.context;
  const std::int64_t sigma_d = draw.sigma_distance, sigma_b = draw.sigma_bearing;
  for (std::int32_t a = 0; a < attempts; ++a) {
    // The draws: the direction from the landmark, the noise of the distance,
    // of the bearing. Every landmark stands beyond a touch line: the
    // direction is uniform over the half circle towards the field (the other
    // half is never inside it).
    const Angle toward_field = c.y > 0 ? -kAngleQuarterTurn : kAngleQuarterTurn;
    const Angle from_landmark = toward_field - kAngleQuarterTurn + Angle{rng_next(rng) >> 1};
    std::int64_t d = c.distance + scaled(gauss_q12(rng), sigma_d);
    if (d < 0) d = 0;
    if (d > kPoseLimit) d = kPoseLimit;
    const Angle bearing = c.bearing + Angle{static_cast<std::uint32_t>(scaled(gauss_q12(rng), sigma_b))};
    const SinCos sc = fine_trig::sincos(from_landmark);
    const auto x = static_cast<mm_q4>(c.x + round_shift(d * sc.cos, kQ30Shift));
    const auto y = static_cast<mm_q4>(c.y + round_shift(d * sc.sin, kQ30Shift));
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
  draw_kernel::LandmarkDraw draw{};
  if (rng == nullptr || out == nullptr || attempts < 1 || attempts > kMaxDrawAttempts ||
      !draw_kernel::prepare_landmark(reading, params, &draw)) {
    return Status::invalid_argument;
  }
  return draw_kernel::draw_landmark(draw, attempts, rng, out);
}

}  // namespace turf
