// turf: the library's constant tables (all in .rodata, built at compile time).
#ifndef TURF_TABLES_HPP
#define TURF_TABLES_HPP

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

}  // namespace turf

#endif  // TURF_TABLES_HPP
