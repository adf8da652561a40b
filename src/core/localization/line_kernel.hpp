// Internal: P(wall/line reading | pose), eq. 4.3.7-4.3.18, for one pose at a
// time with what depends only on the reading computed once (LineContext):
// weigh_line runs it over every particle, line_likelihood over one.
//
// With u_p = y cos(kappa) - x sin(kappa) and line j: u_p = rho_j, the signed
// distance s = rho_j - u_p(pose) gives lambda_j = |s| (eq. 4.3.9) and the
// foot of the perpendicular in the field's direction kappa +- 90 deg (+ where
// s >= 0: the thesis's "r > 0" for lambda = 0), so zeta_j = that direction -
// theta (eq. 4.3.10 without its atan2: the same angle). Only the candidates
// within their distance's reaches (where the sigmas can make the exponent
// < 16) go on to the Gaussian.
#ifndef TURF_CORE_LINE_KERNEL_HPP
#define TURF_CORE_LINE_KERNEL_HPP

#include <cstdint>

#include "likelihood_kernel.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace line_kernel {

constexpr int kWallCount = 8;  // kFieldLines: the 8 walls, then the 3 painted lines

struct LineContext {
  std::int32_t first, count;    // the candidates j = first .. first + count - 1
  std::uint32_t mixture_q32;    // floor(2^32 / count)
  mm_q4 lambda;
  Angle zeta;
  likelihood_q31 best;          // peak(lambda) / count
};

inline bool candidates(LineKind kind, std::int32_t* first, std::int32_t* count) noexcept {
  switch (kind) {
    case LineKind::wall: *first = 0; *count = kWallCount; return true;                              // (4.3.16)
    case LineKind::line: *first = kWallCount; *count = kFieldLineCount - kWallCount; return true;   // (4.3.17)
    case LineKind::unknown: *first = 0; *count = kFieldLineCount; return true;                     // (4.3.18)
  }
  return false;
}

// false for an invalid reading (a kind with no name, lambda < 0).
inline bool valid(const LineReading& r) noexcept {
  std::int32_t first = 0, count = 0;
  return r.lambda >= 0 && candidates(r.kind, &first, &count);
}

// false for an invalid reading.
inline bool make_context(const LineReading& r, LineContext* c) noexcept {
  if (r.lambda < 0 || !candidates(r.kind, &c->first, &c->count)) return false;
  c->mixture_q32 = static_cast<std::uint32_t>((std::uint64_t{1} << 32) / static_cast<std::uint32_t>(c->count));
  c->lambda = r.lambda;
  c->zeta = r.zeta;
  c->best = static_cast<likelihood_q31>(
      (std::uint64_t{likelihood::line_noise_at(r.lambda).peak} * c->mixture_q32) >> 32);
  return true;
}

// u_p of a pose for kSrlDirections' kappa = 0, 90, -45, 45 deg: y, -x and
// (y + x) cos 45, (y - x) cos 45 (tables.cpp asserts the directions), the
// general y cos - x sin without its zero and unit products: the same bits.
struct Projections {
  mm_q4 u[kLineDirections];
};
// x and y within kPoseLimit (< 2^21): the sums and products fit.
inline Projections project(mm_q4 x, mm_q4 y) noexcept {
  const q30 c = kSrlLines.cos[2];
  return Projections{{y, -x, static_cast<mm_q4>(round_shift(std::int64_t{y + x} * c, kQ30Shift)),
                      static_cast<mm_q4>(round_shift(std::int64_t{y - x} * c, kQ30Shift))}};
}

// A candidate `line` at signed distance s = rho_j - u_p from a pose whose
// zeta + theta is `zeta_plus_theta`: false (the density is 0) when it lies
// beyond its table interval's reaches (kLineReach), else what pair_gaussian
// needs. The cheap test every pair takes.
struct PairTerms {
  mm_q4 lambda_j;
  std::uint32_t dlambda;  // |lambda - lambda_j|, 1/16 mm
  std::uint32_t dzeta;    // |zeta - zeta_j|, 2^-20 turn, wrapped (spec NOTE)
};
inline bool within_reach(const LineContext& c, const SrlLine& line, mm_q4 s, Angle zeta_plus_theta,
                         PairTerms* t) noexcept {
  t->lambda_j = s < 0 ? -s : s;  // |s| < 2^22
  const std::uint32_t k = static_cast<std::uint32_t>(t->lambda_j) >> kLineNoiseStepShift;
  const LineReach& reach = kLineReach.r[k < kLineNoiseSteps ? k : kLineNoiseSteps];
  t->dlambda = abs_u32(c.lambda - t->lambda_j);
  if (t->dlambda >= reach.lambda_q4) return false;
  const Angle foot = s >= 0 ? line.foot_if_below : line.foot_if_above;
  t->dzeta = abs_u32((zeta_plus_theta - foot).signed_bam() >> 12);
  return t->dzeta < reach.zeta;
}

// The density (eq. 4.3.14, likelihood_q31 < 2^24) of a pair within reach;
// the Gaussian's factors are interpolated only as far as the pair needs them:
// sigma_lambda's first, sigma_zeta's once t_lambda < 4, the peak once the
// exponent is below 16.
inline std::uint32_t pair_gaussian(PairTerms t) noexcept {
  const likelihood::NoiseSpan n = likelihood::noise_span(t.lambda_j);
  std::uint32_t a = 0, b = 0;
  if (!likelihood::t_squared(t.dlambda, likelihood::interpolate(n.a->inv_lambda_q30, n.b->inv_lambda_q30, n.f), &a) ||
      !likelihood::t_squared(t.dzeta, likelihood::interpolate(n.a->inv_zeta_q30, n.b->inv_zeta_q30, n.f), &b) ||
      a + b >= likelihood::kELimitQ16) {
    return 0;
  }
  return likelihood::density(likelihood::interpolate(n.a->peak, n.b->peak, n.f), a, b);
}

// The mixture's 1 / count (eq. 4.3.16-4.3.18) of a sum of densities (< 11 * 2^24).
inline likelihood_q31 mixture(const LineContext& c, std::uint32_t sum) noexcept {
  return static_cast<likelihood_q31>((std::uint64_t{sum} * c.mixture_q32) >> 32);
}

// P(reading | pose) as a likelihood_q31.
inline likelihood_q31 likelihood_of(const LineContext& c, const Pose& pose) noexcept {
  const Projections p = project(clamp_to_pose_limit(pose.x), clamp_to_pose_limit(pose.y));
  const Angle zeta_plus_theta = c.zeta + pose.theta;  // zeta - zeta_j = zeta + theta - foot direction
  std::uint32_t sum = 0;
  for (int j = c.first; j < c.first + c.count; ++j) {
    const SrlLine& line = kSrlLines.line[j];
    PairTerms t{};
    if (within_reach(c, line, line.rho - p.u[line.direction], zeta_plus_theta, &t)) sum += pair_gaussian(t);
  }
  return mixture(c, sum);
}

}  // namespace line_kernel
}  // namespace turf

#endif  // TURF_CORE_LINE_KERNEL_HPP
