// Internal: P(wall/line reading | pose), eq. 4.3.7-4.3.18, for one pose at a
// time with what depends only on the reading computed once (LineContext):
// weigh_line runs it over every particle, line_likelihood over one.
//
// With u_p = y cos(kappa) - x sin(kappa) and line j: u_p = rho_j, the signed
// distance s = rho_j - u_p(pose) gives lambda_j = |s| (eq. 4.3.9) and the
// foot of the perpendicular in the field's direction kappa +- 90 deg (+ where
// s >= 0: the thesis's "r > 0" for lambda = 0), so zeta_j = that direction -
// theta (eq. 4.3.10 without its atan2: the same angle). sigma_lambda is the
// candidate's (eq. 4.3.12 at lambda_j, kLineNoise), sigma_zeta the reading's
// (eq. 4.3.13 at the read lambda, once a reading: docs/localization.md, "The
// angle noise at the read distance"). Only the candidates within the reaches
// (where the exponent can be below 16) go on to the Gaussian.
#ifndef TURF_CORE_LINE_KERNEL_HPP
#define TURF_CORE_LINE_KERNEL_HPP

#include <cstdint>

#include "likelihood_kernel.hpp"
#include "turf/field.hpp"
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
  likelihood::ZetaNoise zeta_noise;  // eq. 4.3.13 at lambda, times FilterParams::line_zeta_sd_scale
  likelihood_q31 best;          // the peak at lambda_j = lambda, / count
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

// false for an invalid reading; the scale as check_filter_params allows it.
inline bool make_context(const LineReading& r, uq16 zeta_sd_scale, LineContext* c) noexcept {
  if (r.lambda < 0 || !candidates(r.kind, &c->first, &c->count)) return false;
  c->mixture_q32 = static_cast<std::uint32_t>((std::uint64_t{1} << 32) / static_cast<std::uint32_t>(c->count));
  c->lambda = r.lambda;
  c->zeta = r.zeta;
  c->zeta_noise = likelihood::zeta_noise_at(r.lambda, zeta_sd_scale);
  const likelihood_q31 peak = likelihood::peak_of(likelihood::inv_lambda_at(r.lambda), c->zeta_noise);
  c->best = static_cast<likelihood_q31>((std::uint64_t{peak} * c->mixture_q32) >> 32);
  return true;
}

// u_p of a position for kSrlDirections' kappa = 0, 90, -45, 45 deg: y, -x
// and (y + x) cos 45, (y - x) cos 45 (tables.cpp asserts the directions),
// the general y cos - x sin without its zero and unit products: the same
// bits. x and y within kPoseLimit (< 2^21): the sums and products fit.
inline mm_q4 project(std::int32_t direction, mm_q4 x, mm_q4 y) noexcept {
  if (direction == 0) return y;
  if (direction == 1) return -x;
  const mm_q4 v = direction == 2 ? y + x : y - x;
  return static_cast<mm_q4>(round_shift(std::int64_t{v} * kSrlLines.cos[2], kQ30Shift));
}

// A candidate `line` at signed distance s = rho_j - u_p from a pose whose
// zeta + theta is `zeta_plus_theta`: false (the density is 0) when it lies
// beyond the reaches (its lambda_j interval's, kLineNoise; the reading's for
// zeta), else what pair_gaussian needs. The cheap test every pair takes.
struct PairTerms {
  mm_q4 lambda_j;
  std::uint32_t dlambda;  // |lambda - lambda_j|, 1/16 mm
  std::uint32_t dzeta;    // |zeta - zeta_j|, 2^-20 turn, wrapped (spec NOTE)
};
inline bool within_reach(const LineContext& c, const SrlLine& line, mm_q4 s, Angle zeta_plus_theta,
                         PairTerms* t) noexcept {
  t->lambda_j = s < 0 ? -s : s;  // |s| < 2^22
  t->dlambda = abs_u32(c.lambda - t->lambda_j);
  if (t->dlambda >= likelihood::noise_entry(t->lambda_j).reach_lambda_q4) return false;
  const Angle foot = s >= 0 ? line.foot_if_below : line.foot_if_above;
  t->dzeta = abs_u32((zeta_plus_theta - foot).signed_bam() >> 12);
  return t->dzeta < c.zeta_noise.reach_zeta;
}

// The density (eq. 4.3.14, likelihood_q31 < 2^24) of a pair within reach:
// t_zeta first (the reading's factor), then sigma_lambda interpolated at
// lambda_j for t_lambda and the peak.
inline std::uint32_t pair_gaussian(const LineContext& c, PairTerms t) noexcept {
  std::uint32_t a = 0, b = 0;
  if (!likelihood::t_squared(t.dzeta, c.zeta_noise.inv_zeta_q30, &b)) return 0;
  const std::uint32_t inv_lambda = likelihood::inv_lambda_at(t.lambda_j);
  if (!likelihood::t_squared(t.dlambda, inv_lambda, &a)) return 0;
  return likelihood::density(likelihood::peak_of(inv_lambda, c.zeta_noise), a, b);
}

// The mixture's 1 / count (eq. 4.3.16-4.3.18) of a sum of densities (< 11 * 2^24).
inline likelihood_q31 mixture(const LineContext& c, std::uint32_t sum) noexcept {
  return static_cast<likelihood_q31>((std::uint64_t{sum} * c.mixture_q32) >> 32);
}

// Candidate `line`'s density at a position (x, y) within kPoseLimit with
// zeta + theta `zeta_plus_theta` (zeta - zeta_j = zeta + theta - foot direction).
inline std::uint32_t density_of(const LineContext& c, const SrlLine& line, mm_q4 x, mm_q4 y,
                                Angle zeta_plus_theta) noexcept {
  PairTerms t{};
  const mm_q4 s = line.rho - project(line.direction, x, y);
  return within_reach(c, line, s, zeta_plus_theta, &t) ? pair_gaussian(c, t) : 0;
}

// P(reading | pose) as a likelihood_q31, over every candidate.
inline likelihood_q31 likelihood_of(const LineContext& c, const Pose& pose) noexcept {
  const mm_q4 x = clamp_to_pose_limit(pose.x), y = clamp_to_pose_limit(pose.y);
  std::uint32_t sum = 0;
  for (int j = c.first; j < c.first + c.count; ++j) sum += density_of(c, kSrlLines.line[j], x, y, c.zeta + pose.theta);
  return mixture(c, sum);
}

// ------------------------------------------------------------------ the window
//
// zeta + theta of a sample lies within 22.5 deg of one of the eight multiples
// of 45 deg, its foot class; a candidate's foot (eq. 4.3.10: foot_if_below
// where s >= 0, else foot_if_above) is a multiple of 45 deg too. A foot k
// classes from the sample's is (2k - 1) 22.5 deg or more from its zeta +
// theta: beyond the reading's zeta reach once (2k - 1) 22.5 deg is at least
// the reach (window_half_width).
//
// Strictly inside the walls (not on one) the sign of s is the same for every
// wall wherever the sample is, and for each painted line and goal line (all
// at a fixed x) the same within each of the four zones between them. So a
// sample strictly inside needs only its window: the candidates whose foot,
// from its zone, is within the half width of its own class (with the default
// scale one class for readings below 1,705 mm: at most 7 of the 11, one to
// three of the 8 walls; two below 2,850 mm), and gets the same bits as from
// all of them.
constexpr int kFootClasses = 8;
constexpr int kFootClassShift = 29;  // 45 deg = 2^29 binary angle units
constexpr int kFieldZones = 4;       // x in [-1400, -950), [-950, 0), [0, 950), [950, 1400)
constexpr std::int32_t kZoneStartsMm[kFieldZones] = {-1400, -950, 0, 950};

// The foot class of a direction: the nearest multiple of 45 deg (ties up).
inline int foot_class(Angle a) noexcept {
  return static_cast<int>((a.bam + (1u << (kFootClassShift - 1))) >> kFootClassShift);
}
// Strictly inside the walls, for a position within kPoseLimit: the window
// applies (the sums fit 32 bits; the cut corners' bound is one unit short so
// that the rounded diagonal projections are strictly inside too).
inline bool strictly_inside_walls(mm_q4 x, mm_q4 y) noexcept {
  const mm_q4 ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  return ax < kFieldHalfLengthMm * kMmOne && ay < kFieldHalfWidthMm * kMmOne && ax + ay < kWindowCornerSumQ4;
}
// The zone of an x strictly inside the walls.
inline int field_zone(mm_q4 x) noexcept {
  int zone = 0;
  for (int k = 1; k < kFieldZones; ++k) zone += x >= kZoneStartsMm[k] * kMmOne ? 1 : 0;
  return zone;
}
// The foot class line j has from every sample strictly inside the walls in
// `zone`: the sign of s at a point in it (its start plus 100 mm, y = 0).
inline int zone_foot_class(const SrlLine& line, int zone) noexcept {
  const mm_q4 s = line.rho - project(line.direction, (kZoneStartsMm[zone] + 100) * kMmOne, 0);
  return foot_class(s >= 0 ? line.foot_if_below : line.foot_if_above);
}

// The reading's candidates as a sample tests them: row zone * 8 + class for a
// sample strictly inside the walls, kAllRow (all of them) for any other.
constexpr int kAllRow = kFieldZones * kFootClasses;
struct CandidateWindows {
  bool windowed;  // the rows hold fewer than every class (else every sample takes kAllRow)
  std::uint8_t count[kAllRow + 1];
  std::uint8_t line[kAllRow + 1][kFieldLineCount];
};
inline void add_to_window(CandidateWindows* w, int row, int j) noexcept {
  w->line[row][w->count[row]++] = static_cast<std::uint8_t>(j);
}
// How many classes on each side of a sample's a candidate's foot can be and
// still be within the reading's zeta reach: a foot k classes away is at
// least (2k - 1) * 22.5 deg ((2k - 1) 2^16 in 2^-20 turn) from zeta + theta.
// kWindowAll when the window would hold every class.
constexpr int kWindowAll = kFootClasses / 2;
inline int window_half_width(const LineContext& c) noexcept {
  int k = 0;
  while (k < kWindowAll && static_cast<std::uint32_t>(2 * k + 1) << 16 < c.zeta_noise.reach_zeta) ++k;
  return k;
}
inline void make_windows(const LineContext& c, CandidateWindows* w) noexcept {
  const int half_width = window_half_width(c);
  w->windowed = half_width < kWindowAll;
  for (int row = 0; row <= kAllRow; ++row) w->count[row] = 0;
  for (int j = c.first; j < c.first + c.count; ++j) {
    add_to_window(w, kAllRow, j);
    if (!w->windowed) continue;
    for (int zone = 0; zone < kFieldZones; ++zone) {
      const int foot = zone_foot_class(kSrlLines.line[j], zone);
      for (int d = -half_width; d <= half_width; ++d) {
        add_to_window(w, zone * kFootClasses + ((foot + d) & (kFootClasses - 1)), j);
      }
    }
  }
}
// The row of a sample at (x, y) within kPoseLimit with zeta + theta `zeta_plus_theta`.
inline int window_row(const CandidateWindows& w, mm_q4 x, mm_q4 y, Angle zeta_plus_theta) noexcept {
  const bool windowed = w.windowed && strictly_inside_walls(x, y);
  return windowed ? field_zone(x) * kFootClasses + foot_class(zeta_plus_theta) : kAllRow;
}

}  // namespace line_kernel
}  // namespace turf

#endif  // TURF_CORE_LINE_KERNEL_HPP
