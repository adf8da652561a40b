// The one table module: every constant table of the core is defined here.
#include "turf/tables.hpp"

#include <cstdint>

#include "trig_kernel.hpp"
#include "turf/camera.hpp"
#include "turf/field.hpp"

namespace turf {

namespace {

// 2m deg to the nearest binary angle unit (compile time only).
constexpr Angle hough_angle(int m) {
  return Angle{static_cast<std::uint32_t>(
      (static_cast<std::uint64_t>(m) * (std::uint64_t{2} << 32) + 180u) / 360u)};
}

constexpr q14 to_q14(q30 v) { return static_cast<q14>(round_shift32(v, kQ30Shift - kQ14Shift)); }

constexpr HoughTrig make_hough_trig() {
  HoughTrig t{};
  for (int m = 0; m < kHoughAngles; ++m) {
    const SinCos sc = trig::sincos(hough_angle(m));
    t.cos[m] = to_q14(sc.cos);
    t.sin[m] = to_q14(sc.sin);
  }
  return t;
}

}  // namespace

constexpr HoughTrig kHoughTrig = make_hough_trig();

namespace {

// rho in whole pixels, rounded half up, of the corners of the image's
// extent in 1/16 px (x in {-8, 1400}, y in {-8, 952}) at every theta_m.
constexpr bool rho_bounds_are(int lo, int hi) {
  int seen_lo = 1 << 20, seen_hi = -(1 << 20);
  for (int m = 0; m < kHoughAngles; ++m) {
    for (int x = -8; x <= 1400; x += 1408) {
      for (int y = -8; y <= 952; y += 960) {
        const int rho = (x * kHoughTrig.cos[m] + y * kHoughTrig.sin[m] + (1 << 17)) >> 18;
        seen_lo = rho < seen_lo ? rho : seen_lo;
        seen_hi = rho > seen_hi ? rho : seen_hi;
      }
    }
  }
  return seen_lo == lo && seen_hi == hi;
}
static_assert(rho_bounds_are(kHoughRhoMin, kHoughRhoMax), "kHoughRhoMin/Max are the exact bounds");

// cos(180 - theta) = -cos(theta) and sin(180 - theta) = sin(theta) hold
// exactly in the table: the Hough votes the angles m and 90 - m together.
constexpr bool mirror_symmetric() {
  for (int m = 1; m < kHoughAngles / 2; ++m) {
    if (kHoughTrig.cos[kHoughAngles - m] != -kHoughTrig.cos[m] || kHoughTrig.sin[kHoughAngles - m] != kHoughTrig.sin[m]) {
      return false;
    }
  }
  return true;
}
static_assert(mirror_symmetric(), "kHoughTrig is symmetric about 90 deg");

}  // namespace

// Table 3.1 (mm, +-0.5 mm): the resting postures of the thesis's gait.
constexpr Posture kThesisPostures[kThesisPostureCount] = {
    {"forward1", {75 * kMmOne, 80 * kMmOne, 125 * kMmOne}},
    {"forward2", {80 * kMmOne, 75 * kMmOne, 125 * kMmOne}},
    {"backward1", {80 * kMmOne, 83 * kMmOne, 110 * kMmOne}},
    {"backward2", {83 * kMmOne, 80 * kMmOne, 112 * kMmOne}},
    {"turn1", {80 * kMmOne, 80 * kMmOne, 113 * kMmOne}},
};

}  // namespace turf

namespace turf {

// Spec sec. 1 (thesis table in sec. 4.3): rho in mm_q16; 1000 sqrt(2) mm is
// 92681900 / 65536 (4e-7 mm short).
constexpr mm_q16 kCornerRho = 92681900;
constexpr FieldLine kFieldLines[kFieldLineCount] = {
    {"touch line 1", mm_to_q16(900), angle_from_deg(0), FeatureKind::wall},
    {"touch line 2", mm_to_q16(-900), angle_from_deg(0), FeatureKind::wall},
    {"goal line 1", mm_to_q16(1400), angle_from_deg(90), FeatureKind::wall},
    {"goal line 2", mm_to_q16(-1400), angle_from_deg(90), FeatureKind::wall},
    {"corner 1", kCornerRho, angle_from_deg(-45), FeatureKind::wall},
    {"corner 2", kCornerRho, angle_from_deg(45), FeatureKind::wall},
    {"corner 3", -kCornerRho, angle_from_deg(-45), FeatureKind::wall},
    {"corner 4", -kCornerRho, angle_from_deg(45), FeatureKind::wall},
    {"penalty line 1", mm_to_q16(950), angle_from_deg(90), FeatureKind::line},
    {"penalty line 2", mm_to_q16(-950), angle_from_deg(90), FeatureKind::line},
    {"halfway line", mm_to_q16(0), angle_from_deg(90), FeatureKind::line},
};

constexpr Landmark kLandmarks[kLandmarkCount] = {
    {"pink/sky blue", mm_to_q16(-1350), mm_to_q16(1100), kCdtPink, kCdtSkyBlue},
    {"pink/green", mm_to_q16(0), mm_to_q16(1100), kCdtPink, kCdtGreen},
    {"pink/yellow", mm_to_q16(1350), mm_to_q16(1100), kCdtPink, kCdtYellow},
    {"sky blue/pink", mm_to_q16(-1350), mm_to_q16(-1100), kCdtSkyBlue, kCdtPink},
    {"green/pink", mm_to_q16(0), mm_to_q16(-1100), kCdtGreen, kCdtPink},
    {"yellow/pink", mm_to_q16(1350), mm_to_q16(-1100), kCdtYellow, kCdtPink},
};

}  // namespace turf
