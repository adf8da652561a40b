// The one table module: every constant table of the core is defined here.
#include "turf/tables.hpp"

#include <cstdint>

#include "trig_kernel.hpp"
#include "turf/camera.hpp"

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

// Table 3.1 (mm, +-0.5 mm): the resting postures of the thesis's gait.
constexpr Posture kThesisPostures[kThesisPostureCount] = {
    {"forward1", {75 * kMmOne, 80 * kMmOne, 125 * kMmOne}},
    {"forward2", {80 * kMmOne, 75 * kMmOne, 125 * kMmOne}},
    {"backward1", {80 * kMmOne, 83 * kMmOne, 110 * kMmOne}},
    {"backward2", {83 * kMmOne, 80 * kMmOne, 112 * kMmOne}},
    {"turn1", {80 * kMmOne, 80 * kMmOne, 113 * kMmOne}},
};

}  // namespace turf
