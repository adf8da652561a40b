// The one table module: every constant table of the core is defined here.
#include "turf/tables.hpp"

#include <cstdint>

#include "core/localization/likelihood_kernel.hpp"
#include "core/localization/line_noise_model.hpp"
#include "core/numerics/exp_kernel.hpp"
#include "core/numerics/trig_kernel.hpp"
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

// ------------------------------------------------------------------ localization

namespace turf {

namespace {

constexpr SinTable make_sin_table() {
  SinTable t{};
  for (int k = 0; k <= kSinTableSteps; ++k) {
    // k * 2^30 / 512 binary angle units: exact.
    t.v[k] = trig::sin(Angle{static_cast<std::uint32_t>(k) << (30 - 9)});
  }
  return t;
}
static_assert(kSinTableSteps == 1 << 9, "the shift above");

constexpr Exp2Table make_exp2_table() {
  Exp2Table t{};
  for (int k = 0; k < kExp2Steps; ++k) {
    t.v[k] = static_cast<q30>(exp_kernel::exp2_neg_fraction(static_cast<std::uint32_t>(k) << 24));
  }
  t.v[0] = kQ30One;               // 2^-0 exactly (the kernel's is 1 unit short)
  t.v[kExp2Steps] = kQ30One / 2;  // 2^-1
  return t;
}

// Eq. 4.3.12 (line_noise_model.hpp).
using line_noise_model::sigma_lambda_e4;
constexpr std::int64_t div_round_u(std::int64_t num, std::int64_t den) { return (2 * num + den) / (2 * den); }

constexpr std::int64_t kInvSqrt2 = likelihood::kInvSqrt2Q30;

constexpr LineNoiseTable make_line_noise() {
  LineNoiseTable t{};
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    // 2^30 / (sqrt 2 * 16 sl / 10^4): per 1/16 mm.
    t.e[k].inv_lambda_q30 = static_cast<std::uint32_t>(div_round_u(kInvSqrt2 * 10000, 16 * sigma_lambda_e4(16 * k)));
  }
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const std::uint32_t a = t.e[k].inv_lambda_q30, b = t.e[k < kLineNoiseSteps ? k + 1 : k].inv_lambda_q30;
    const std::uint64_t inv = a < b ? a : b;
    t.e[k].reach_lambda_q4 = static_cast<std::uint32_t>(((std::uint64_t{1} << 32) + inv - 1) / inv);
  }
  return t;
}

// likelihood::interpolate multiplies a step's difference by up to 255 in 32
// bits: every step differs by less than 2^23; and the peak (line_kernel)
// multiplies an interpolated inverse below 2^23.
constexpr bool line_noise_fits(const LineNoiseTable& t) {
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const std::uint32_t a = t.e[k].inv_lambda_q30, b = t.e[k < kLineNoiseSteps ? k + 1 : k].inv_lambda_q30;
    if (a >= (1u << 23) || (a > b ? a - b : b - a) >= (1u << 23)) return false;
  }
  return true;
}

// The field's lines for the SRL: kFieldLines' kappas are 0, 90, -45 and 45 deg.
constexpr Angle kSrlDirections[kLineDirections] = {angle_from_deg(0), angle_from_deg(90), angle_from_deg(-45),
                                                  angle_from_deg(45)};
// The field's eight vertices (mm): the walls' corners where the cut corners meet them.
constexpr std::int32_t kFieldVerticesMm[8][2] = {{1400, 600},  {1100, 900},  {-1100, 900},  {-1400, 600},
                                                 {-1400, -600}, {-1100, -900}, {1100, -900}, {1400, -600}};
// The part of each line inside the field (mm), in kFieldLines' order.
constexpr std::int32_t kSrlSegmentsMm[kFieldLineCount][4] = {
    {-1100, 900, 1100, 900},    // touch line 1: y = 900
    {-1100, -900, 1100, -900},  // touch line 2: y = -900
    {-1400, -600, -1400, 600},  // goal line 1: x = -1400
    {1400, -600, 1400, 600},    // goal line 2: x = 1400
    {1100, 900, 1400, 600},     // corner 1: x + y = 2000
    {-1100, 900, -1400, 600},   // corner 2: y - x = 2000
    {-1100, -900, -1400, -600}, // corner 3: x + y = -2000
    {1100, -900, 1400, -600},   // corner 4: x - y = 2000
    {-950, -900, -950, 900},    // penalty line 1: x = -950
    {950, -900, 950, 900},      // penalty line 2: x = 950
    {0, -900, 0, 900},          // halfway line: x = 0
};

constexpr SrlLines make_srl_lines() {
  SrlLines t{};
  for (int p = 0; p < kLineDirections; ++p) {
    const SinCos sc = trig::sincos(kSrlDirections[p]);
    t.cos[p] = sc.cos;
    t.sin[p] = sc.sin;
  }
  for (int j = 0; j < kFieldLineCount; ++j) {
    const FieldLine& f = kFieldLines[j];
    SrlLine& l = t.line[j];
    l.direction = -1;
    for (int p = 0; p < kLineDirections; ++p) {
      if (kSrlDirections[p] == f.kappa) l.direction = p;
    }
    l.rho = static_cast<mm_q4>(round_shift(f.rho, kMm16Shift - kMmShift));
    l.foot_if_below = f.kappa + kAngleQuarterTurn;
    l.foot_if_above = f.kappa - kAngleQuarterTurn;
    l.from_x = kSrlSegmentsMm[j][0] * kMmOne;
    l.from_y = kSrlSegmentsMm[j][1] * kMmOne;
    l.to_x = kSrlSegmentsMm[j][2] * kMmOne;
    l.to_y = kSrlSegmentsMm[j][3] * kMmOne;
  }
  return t;
}

// Every line has one of the four directions, and both ends of its segment
// lie on it (to within the corner rho's rounding, 1/16 mm).
constexpr bool srl_lines_consistent(const SrlLines& t) {
  for (const SrlLine& l : t.line) {
    if (l.direction < 0) return false;
    const std::int64_t c = t.cos[l.direction], s = t.sin[l.direction];
    for (int end = 0; end < 2; ++end) {
      const std::int64_t x = end == 0 ? l.from_x : l.to_x, y = end == 0 ? l.from_y : l.to_y;
      const std::int64_t u = round_shift(y * c - x * s, kQ30Shift);
      if (u - l.rho > 1 || l.rho - u > 1) return false;
    }
  }
  return true;
}

}  // namespace

constexpr SinTable kSinTable = make_sin_table();
static_assert(kSinTable.v[0] == 0 && kSinTable.v[kSinTableSteps] == kQ30One, "sin 0 = 0, sin 90 = 1");
// fine_trig::sin_quarter interpolates with one unsigned multiply: every step
// rises, by less than 2^22.
constexpr bool sin_steps_rise(const SinTable& t) {
  for (int i = 0; i < kSinTableSteps; ++i) {
    if (t.v[i + 1] < t.v[i] || t.v[i + 1] - t.v[i] >= (1 << 22)) return false;
  }
  return true;
}
static_assert(sin_steps_rise(kSinTable), "kSinTable rises in steps below 2^22");

constexpr GaussQuantiles kGaussQuantiles = {{
    0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150,
    160, 170, 181, 191, 201, 211, 221, 231, 241, 251, 261, 271, 281, 291, 301, 311,
    321, 331, 341, 351, 361, 371, 382, 392, 402, 412, 422, 432, 442, 452, 462, 472,
    482, 492, 503, 513, 523, 533, 543, 553, 563, 573, 584, 594, 604, 614, 624, 634,
    644, 654, 665, 675, 685, 695, 705, 716, 726, 736, 746, 756, 766, 777, 787, 797,
    807, 818, 828, 838, 848, 858, 869, 879, 889, 900, 910, 920, 930, 941, 951, 961,
    972, 982, 992, 1003, 1013, 1023, 1034, 1044, 1054, 1065, 1075, 1085, 1096, 1106, 1117, 1127,
    1137, 1148, 1158, 1169, 1179, 1190, 1200, 1211, 1221, 1232, 1242, 1253, 1263, 1274, 1284, 1295,
    1305, 1316, 1326, 1337, 1347, 1358, 1369, 1379, 1390, 1400, 1411, 1422, 1432, 1443, 1454, 1464,
    1475, 1486, 1497, 1507, 1518, 1529, 1539, 1550, 1561, 1572, 1583, 1593, 1604, 1615, 1626, 1637,
    1648, 1658, 1669, 1680, 1691, 1702, 1713, 1724, 1735, 1746, 1757, 1768, 1779, 1790, 1801, 1812,
    1823, 1834, 1845, 1856, 1868, 1879, 1890, 1901, 1912, 1923, 1935, 1946, 1957, 1968, 1979, 1991,
    2002, 2013, 2025, 2036, 2047, 2059, 2070, 2081, 2093, 2104, 2116, 2127, 2139, 2150, 2162, 2173,
    2185, 2196, 2208, 2220, 2231, 2243, 2255, 2266, 2278, 2290, 2301, 2313, 2325, 2337, 2348, 2360,
    2372, 2384, 2396, 2408, 2420, 2432, 2444, 2456, 2468, 2480, 2492, 2504, 2516, 2528, 2540, 2552,
    2565, 2577, 2589, 2601, 2613, 2626, 2638, 2650, 2663, 2675, 2688, 2700, 2713, 2725, 2738, 2750,
    2763, 2775, 2788, 2801, 2813, 2826, 2839, 2851, 2864, 2877, 2890, 2903, 2916, 2929, 2942, 2955,
    2968, 2981, 2994, 3007, 3020, 3033, 3046, 3060, 3073, 3086, 3100, 3113, 3126, 3140, 3153, 3167,
    3180, 3194, 3207, 3221, 3235, 3248, 3262, 3276, 3290, 3304, 3318, 3331, 3345, 3359, 3374, 3388,
    3402, 3416, 3430, 3444, 3459, 3473, 3487, 3502, 3516, 3531, 3545, 3560, 3575, 3589, 3604, 3619,
    3634, 3649, 3664, 3679, 3694, 3709, 3724, 3739, 3754, 3770, 3785, 3800, 3816, 3831, 3847, 3862,
    3878, 3894, 3910, 3925, 3941, 3957, 3973, 3989, 4005, 4022, 4038, 4054, 4071, 4087, 4104, 4120,
    4137, 4154, 4170, 4187, 4204, 4221, 4238, 4256, 4273, 4290, 4307, 4325, 4342, 4360, 4378, 4396,
    4414, 4431, 4450, 4468, 4486, 4504, 4523, 4541, 4560, 4578, 4597, 4616, 4635, 4654, 4673, 4692,
    4712, 4731, 4751, 4771, 4790, 4810, 4830, 4851, 4871, 4891, 4912, 4932, 4953, 4974, 4995, 5016,
    5038, 5059, 5080, 5102, 5124, 5146, 5168, 5191, 5213, 5236, 5258, 5281, 5304, 5328, 5351, 5375,
    5399, 5423, 5447, 5471, 5496, 5520, 5545, 5571, 5596, 5622, 5647, 5673, 5700, 5726, 5753, 5780,
    5807, 5835, 5863, 5891, 5919, 5948, 5977, 6006, 6035, 6065, 6095, 6126, 6157, 6188, 6219, 6251,
    6284, 6316, 6350, 6383, 6417, 6452, 6486, 6522, 6558, 6594, 6631, 6668, 6706, 6745, 6784, 6824,
    6865, 6906, 6948, 6990, 7034, 7078, 7123, 7169, 7216, 7264, 7312, 7362, 7413, 7465, 7519, 7574,
    7630, 7687, 7746, 7807, 7870, 7934, 8001, 8069, 8141, 8214, 8290, 8370, 8452, 8538, 8628, 8723,
    8822, 8927, 9038, 9156, 9282, 9418, 9565, 9725, 9902, 10100, 10324, 10584, 10896, 11287, 11820, 12686,
    14283,
}};

// move_particle clamps a caller's deviates to +-14336 (3.5 sd), gauss_q12's range.
static_assert(kGaussQuantiles.q12[kGaussBins] < 14336, "gauss_q12 stays within 3.5 sd");

constexpr Exp2Table kExp2Table = make_exp2_table();
static_assert(kExp2Table.v[0] == kQ30One, "2^0 = 1");

constexpr LineNoiseTable kLineNoise = make_line_noise();
static_assert(line_noise_fits(kLineNoise), "kLineNoise interpolates in 32 bits, below 2^23");

// draw_from_landmark draws on the half circle towards the field: every
// landmark must stand beyond a touch line.
constexpr bool landmarks_beyond_touch_lines() {
  for (const Landmark& l : kLandmarks) {
    if (l.y < mm_to_q16(900) && l.y > mm_to_q16(-900)) return false;
  }
  return true;
}
static_assert(landmarks_beyond_touch_lines(), "the landmarks stand beyond the touch lines");
// kLandmarkDrawReachMm: every field vertex (the farthest points of the
// convex field) is within it of every landmark.
constexpr bool field_within_draw_reach() {
  for (const Landmark& l : kLandmarks) {
    for (const auto& v : kFieldVerticesMm) {
      const std::int64_t dx = v[0] - l.x / 65536, dy = v[1] - l.y / 65536;
      if (dx * dx + dy * dy >= std::int64_t{kLandmarkDrawReachMm} * kLandmarkDrawReachMm) return false;
    }
  }
  return true;
}
static_assert(field_within_draw_reach(), "every field point is within kLandmarkDrawReachMm of every landmark");

constexpr SrlLines kSrlLines = make_srl_lines();
static_assert(srl_lines_consistent(kSrlLines), "kSrlLines matches kFieldLines");
// line_kernel::project writes u_p out for these four directions.
static_assert(kSrlLines.cos[0] == kQ30One && kSrlLines.sin[0] == 0 && kSrlLines.cos[1] == 0 &&
                  kSrlLines.sin[1] == kQ30One && kSrlLines.sin[2] == -kSrlLines.cos[2] &&
                  kSrlLines.sin[3] == kSrlLines.cos[3] && kSrlLines.cos[2] == kSrlLines.cos[3],
              "kSrlDirections are 0, 90, -45 and 45 deg");

constexpr bool corner_sum_strictly_inside(const SrlLines& t) {
  const std::int64_t v = kWindowCornerSumQ4 - 1;  // the largest |x| + |y| the window takes
  for (const SrlLine& l : t.line) {
    if (l.direction < 2) continue;
    const std::int64_t rho = l.rho < 0 ? -std::int64_t{l.rho} : l.rho;
    const std::int64_t up = round_shift(v * t.cos[l.direction], kQ30Shift);
    const std::int64_t down = -round_shift(-v * t.cos[l.direction], kQ30Shift);
    if (up >= rho || down >= rho) return false;
  }
  return true;
}
static_assert(corner_sum_strictly_inside(kSrlLines), "inside kWindowCornerSumQ4 no corner's s is 0");

}  // namespace turf
