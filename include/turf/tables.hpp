// turf: the library's constant tables (all in .rodata, built at compile time).
#ifndef TURF_TABLES_HPP
#define TURF_TABLES_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/field.hpp"
#include "turf/fixed.hpp"

namespace turf {

// Hough transform angles (thesis sec. 2.3.3): theta_m = 2m deg, m = 0..89.
constexpr int kHoughAngles = 90;

// cos and sin of theta_m in q14 (1.0 = 16384), rounded to nearest: the
// thesis's "table at 0, 2, ..., 178 deg" that replaced the C library's sin/cos.
// Built from the core's own integer sin/cos; a test checks every entry
// against libm. The double reference uses these same values (declared data).
struct HoughTrig {
  q14 cos[kHoughAngles];
  q14 sin[kHoughAngles];
};
extern const HoughTrig kHoughTrig;

// The range of rho (whole pixels) over every point of the image, x in
// [-0.5, 87.5] and y in [-0.5, 59.5], at every theta_m, with kHoughTrig and
// the Hough's rounding (lines.hpp): the extremes of a linear function on a
// rectangle are at its corners; tables.cpp checks them at compile time.
constexpr int kHoughRhoMin = -87;
constexpr int kHoughRhoMax = 106;
constexpr int kHoughRhoCells = kHoughRhoMax - kHoughRhoMin + 1;

// ------------------------------------------------------------------ localization (localization.hpp)

// sin(k * 90 deg / 512), k = 0..512, in q30: a quarter wave that any sin or
// cos interpolates linearly (src/core/numerics/fine_trig.hpp; error < 1.2e-6). Built
// from the core's own sin (trig_kernel.hpp).
constexpr int kSinTableSteps = 512;
struct SinTable {
  q30 v[kSinTableSteps + 1];
};
extern const SinTable kSinTable;

// The standard normal quantiles of gauss_q12 in q12: q[i] = Phi^-1(1/2 +
// i / 1024) for i = 0..511 and q[512] = Phi^-1(1/2 + 511.75 / 1024), rounded
// to nearest (generated with Python's statistics.NormalDist; a test checks
// every entry against the reference's inverse CDF).
constexpr int kGaussBins = 512;
struct GaussQuantiles {
  std::int16_t q12[kGaussBins + 1];
};
extern const GaussQuantiles kGaussQuantiles;

// 2^-(k / 256), k = 0..256, in q30 (2^-0 = 2^30 exactly), from the core's own
// exp kernel: exp(-e) = 2^-(e log2 e) of the likelihoods, interpolated.
constexpr int kExp2Steps = 256;
struct Exp2Table {
  q30 v[kExp2Steps + 1];
};
extern const Exp2Table kExp2Table;

// The wall/line noise model's distance part, eq. 4.3.12, at lambda_j = 16 k
// mm, k = 0..256 (kLineNoiseStepShift: 2^8 q4 units a step). Computed at
// compile time in integers from the equation's exact decimal coefficients:
//   sigma_lambda = (2 l^2 - 869 l + 196950) / 10^4 mm  (l in mm).
// The angle part, eq. 4.3.13, is taken at the read lambda, once a reading
// (localization.hpp, line_noise).
constexpr int kLineNoiseStepShift = 8;
constexpr int kLineNoiseSteps = 256;
struct LineNoiseEntry {
  std::uint32_t inv_lambda_q30;  // 1 / (sqrt 2 sigma_lambda), per 1/16 mm, q30
  // Over the interval from this entry to the next (the last: beyond it), the
  // least |lambda - lambda_j| (1/16 mm) whose t is 4 or more whatever the
  // interpolated sigma: ceil(2^32 / the interval's smaller inv_lambda_q30).
  // The line kernel drops a candidate at it before it interpolates anything.
  std::uint32_t reach_lambda_q4;
};
// The sigmas themselves at the same steps (the reset's draws need them;
// computed, not stored): round(16 sigma_lambda) in mm_q4 and round(sigma_zeta
// 2^32 / 360) in binary angle units at lambda = 16 k mm, 0 <= k <= kLineNoiseSteps.
std::int32_t line_sigma_lambda_q4(std::int32_t k) noexcept;
std::uint32_t line_sigma_zeta_bam(std::int32_t k) noexcept;
struct LineNoiseTable {
  LineNoiseEntry e[kLineNoiseSteps + 1];
};
extern const LineNoiseTable kLineNoise;
// The window's "strictly inside the walls" for the cut corners: |x| + |y|
// below this (1/16 mm), one unit short of 2000 mm, keeps the rounded diagonal
// projection strictly inside the corners' rho (tables.cpp asserts it).
constexpr std::int32_t kWindowCornerSumQ4 = 2000 * 16 - 1;

// A landmark draw's distance is clamped to this: every point of the field is
// nearer to every landmark (3.3 m at most; tables.cpp asserts it).
constexpr std::int32_t kLandmarkDrawReachMm = 8000;

// The field's eleven lines as the SRL weighs them (kFieldLines): line j is
// u_p(x, y) = rho_j with u_p = y cos(kappa) - x sin(kappa) for one of the
// kLineDirections distinct kappas p; the direction from a robot to its foot
// of perpendicular is kappa + 90 deg where u < rho and kappa - 90 deg where
// u > rho; and the part of the line inside the field runs from `from` to `to`.
constexpr int kLineDirections = 4;  // kappa = 0, 90, -45, 45 deg
struct SrlLine {
  std::int32_t direction;  // p
  mm_q4 rho;
  Angle foot_if_below;  // kappa + 90 deg: towards the foot where u < rho
  Angle foot_if_above;  // kappa - 90 deg
  mm_q4 from_x, from_y, to_x, to_y;
};
struct SrlLines {
  q30 cos[kLineDirections], sin[kLineDirections];
  SrlLine line[kFieldLineCount];
};
extern const SrlLines kSrlLines;

}  // namespace turf

#endif  // TURF_TABLES_HPP
