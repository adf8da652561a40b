// The one table module: every constant table of the core is defined here.
#include "turf/tables.hpp"

#include <cstdint>

#include "trig_kernel.hpp"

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

}  // namespace turf
