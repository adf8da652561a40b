// Internal: P(wall/line reading | pose), eq. 4.3.7-4.3.18, for one pose at a
// time with what depends only on the reading computed once (LineContext):
// weigh_line runs it over every particle, line_likelihood over one.
//
// With u_p = y cos(kappa) - x sin(kappa) and line j: u_p = rho_j, the signed
// distance s = rho_j - u_p(pose) gives lambda_j = |s| (eq. 4.3.9) and the
// foot of the perpendicular in the field's direction kappa +- 90 deg (+ where
// s >= 0: the thesis's "r > 0" for lambda = 0), so zeta_j = that direction -
// theta (eq. 4.3.10 without its atan2: the same angle). Only the candidates
// within the context's lambda window (where sigma_lambda can make the
// exponent < 16) and zeta window go on to the Gaussian.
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
  mm_q4 window_lo, window_hi;   // lambda_j outside [lo, hi]: exponent >= 16
  std::uint32_t zeta_window;    // |zeta - zeta_j| in 2^-20 turn at or beyond it: exponent >= 16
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
inline bool make_context(const LineReading& r, LineContext* c) noexcept {
  if (r.lambda < 0 || !candidates(r.kind, &c->first, &c->count)) return false;
  c->mixture_q32 = static_cast<std::uint32_t>((std::uint64_t{1} << 32) / static_cast<std::uint32_t>(c->count));
  c->lambda = r.lambda;
  c->zeta = r.zeta;
  c->best = static_cast<likelihood_q31>(
      (std::uint64_t{likelihood::line_noise_at(r.lambda).peak} * c->mixture_q32) >> 32);
  // The lambda window: every table interval [16 k, 16 (k + 1)) mm (and the
  // clamped one beyond) that a lambda_j with t_lambda < 4 could lie in, with
  // the interval's smaller 1 / (sqrt 2 sigma) (sigma is convex: largest at an end).
  c->window_lo = 1;
  c->window_hi = 0;
  std::uint32_t inv_zeta_min = 0xFFFFFFFFu;
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const std::int64_t lo = std::int64_t{k} << kLineNoiseStepShift;
    const std::int64_t hi = k < kLineNoiseSteps ? lo + (1 << kLineNoiseStepShift) : std::int64_t{0x7FFFFFFF};
    const LineNoiseEntry& a = kLineNoise.e[k];
    const LineNoiseEntry& b = kLineNoise.e[k < kLineNoiseSteps ? k + 1 : k];
    const std::uint32_t inv = a.inv_lambda_q30 < b.inv_lambda_q30 ? a.inv_lambda_q30 : b.inv_lambda_q30;
    const std::int64_t gap = r.lambda < lo ? lo - r.lambda : r.lambda > hi ? r.lambda - hi : 0;
    if (static_cast<std::uint64_t>(gap) * inv >= likelihood::kTLimitQ30) continue;
    if (c->window_lo > c->window_hi) c->window_lo = static_cast<mm_q4>(lo);
    c->window_hi = static_cast<mm_q4>(hi);
    inv_zeta_min = b.inv_zeta_q30 < inv_zeta_min ? b.inv_zeta_q30 : inv_zeta_min;  // sigma_zeta grows with lambda
  }
  // The zeta window: the least |dzeta| with t_zeta >= 4 at the window's largest sigma_zeta.
  std::uint32_t q = 0xFFFFFFFFu;
  if (inv_zeta_min != 0 && inv_zeta_min != 0xFFFFFFFFu) {
    udiv64_32(likelihood::kTLimitQ30 + inv_zeta_min - 1, inv_zeta_min, &q, nullptr);  // ceil
  }
  c->zeta_window = q;
  return true;
}

// P(reading | pose) as a likelihood_q31.
inline likelihood_q31 likelihood_of(const LineContext& c, const Pose& pose) noexcept {
  if (c.window_lo > c.window_hi) return 0;
  // u_p for the four directions (|x|, |y| <= 100 m q4 < 2^21: the products fit).
  mm_q4 u[kLineDirections];
  for (int p = 0; p < kLineDirections; ++p) {
    u[p] = static_cast<mm_q4>(
        round_shift(std::int64_t{pose.y} * kSrlLines.cos[p] - std::int64_t{pose.x} * kSrlLines.sin[p], kQ30Shift));
  }
  const Angle zeta_plus_theta = c.zeta + pose.theta;  // zeta - zeta_j = zeta + theta - foot direction
  std::uint64_t sum = 0;
  for (int j = c.first; j < c.first + c.count; ++j) {
    const SrlLine& line = kSrlLines.line[j];
    const mm_q4 s = line.rho - u[line.direction];  // |s| < 2^22
    const mm_q4 lambda_j = s < 0 ? -s : s;
    if (lambda_j < c.window_lo || lambda_j > c.window_hi) continue;
    const Angle foot = s >= 0 ? line.foot_if_below : line.foot_if_above;
    const std::int32_t dzeta = (zeta_plus_theta - foot).signed_bam() >> 12;  // 2^-20 turn, wrapped (spec NOTE)
    const std::uint32_t dzeta_abs = abs_u32(dzeta);
    if (dzeta_abs >= c.zeta_window) continue;
    const LineNoise noise = likelihood::line_noise_at(lambda_j);
    const std::int32_t dlambda = c.lambda - lambda_j;
    std::uint32_t a = 0, b = 0;
    if (!likelihood::t_squared(abs_u32(dlambda), noise.inv_lambda_q30, &a) ||
        !likelihood::t_squared(dzeta_abs, noise.inv_zeta_q30, &b)) {
      continue;
    }
    sum += likelihood::density(noise.peak, a, b);  // eq. 4.3.14
  }
  // The mixture's 1 / count (eq. 4.3.16-4.3.18); sum < 11 * 2^24.
  return static_cast<likelihood_q31>((sum * c.mixture_q32) >> 32);
}

}  // namespace line_kernel
}  // namespace turf

#endif  // TURF_CORE_LINE_KERNEL_HPP
