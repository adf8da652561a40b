// What the stages of the double reference (localization.cpp) and its whole
// filter (localization_filter.cpp) share: the formats' units and the two
// helpers both use. Private to src/reference; not part of localization.hpp.
#ifndef TURF_REFERENCE_LOCALIZATION_UNITS_HPP
#define TURF_REFERENCE_LOCALIZATION_UNITS_HPP

#include <cstddef>

#include "turf/localization.hpp"

namespace turf {
namespace ref {
namespace detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwo32 = 4294967296.0;
constexpr double kDegPerBam = 360.0 / kTwo32;  // 45 / 2^29: exact
constexpr double kQ16 = 65536.0;
constexpr double kQ4 = 16.0;
constexpr double kPoseLimitMm = 100000.0;  // localization.hpp: kPoseLimit
constexpr std::size_t kN = kParticleCount;

inline double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }
inline double gauss(Rng* rng) { return gauss_q12(rng) / 4096.0; }

}  // namespace detail
}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_LOCALIZATION_UNITS_HPP
