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

}  // namespace turf

#endif  // TURF_TABLES_HPP
