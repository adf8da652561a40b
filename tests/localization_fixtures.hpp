// What the Sensor Resetting Localization tests of tests/test_localization_*.cpp
// share (the differential ones have localization_differential_fixtures.hpp):
// the formats in mm and degrees, the filter on the heap, and the exact readings
// of a true robot.
//
// The helpers stand in the anonymous namespace the tests stand in, as they did
// when each suite was one file: every test file has its own copy.
#ifndef TURF_TESTS_LOCALIZATION_FIXTURES_HPP
#define TURF_TESTS_LOCALIZATION_FIXTURES_HPP

#include <cmath>
#include <cstdint>
#include <memory>

#include "turf/localization.hpp"

namespace turf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBamPerDeg = 4294967296.0 / 360.0;

inline double deg_of(Angle a) { return static_cast<double>(a.signed_bam()) / kBamPerDeg; }
inline Angle angle_of(double deg) {
  return Angle{static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(deg * kBamPerDeg)))};
}
inline mm_q4 q4(double mm) { return static_cast<mm_q4>(std::lround(mm * 16)); }
inline double mm_of(mm_q4 v) { return v / 16.0; }

inline std::uint64_t weight_sum(const ParticleFilter& f) {
  std::uint64_t s = 0;
  for (const Particle& p : f.particles) s += p.weight;
  return s;
}

// The filter and its workspace live on the heap here (56 KB; the target
// places them in static storage).
struct Fixture {
  std::unique_ptr<ParticleFilter> filter = std::make_unique<ParticleFilter>();
  std::unique_ptr<FilterWorkspace> workspace = std::make_unique<FilterWorkspace>();
};

// ------------------------------------------------------------------ a true robot and exact readings

struct TruePose {
  double x, y, theta;  // mm, deg
};

// The exact (lambda, zeta) of line j from a pose (eq. 4.3.7-4.3.10 in double).
inline LineReading exact_line_reading(const TruePose& p, int j, LineKind kind) {
  const FieldLine& l = kFieldLines[j];
  const double k = static_cast<double>(l.kappa.signed_bam()) * 2 * kPi / 4294967296.0, rho = l.rho / 65536.0;
  const double s = rho - (p.y * std::cos(k) - p.x * std::sin(k));
  const double foot = (s >= 0 ? k + kPi / 2 : k - kPi / 2) * 180 / kPi;
  return LineReading{kind, q4(std::fabs(s)), angle_of(foot - p.theta)};
}

// The nearest line of a kind (walls 0..7, painted lines 8..10).
inline int nearest_line(const TruePose& p, bool wall) {
  int best = -1;
  double best_d = 1e9;
  for (int j = wall ? 0 : 8; j < (wall ? 8 : kFieldLineCount); ++j) {
    const LineReading r = exact_line_reading(p, j, LineKind::unknown);
    if (mm_of(r.lambda) < best_d) {
      best_d = mm_of(r.lambda);
      best = j;
    }
  }
  return best;
}

inline LandmarkReading exact_landmark_reading(const TruePose& p, int k) {
  const double lx = kLandmarks[k].x / 65536.0, ly = kLandmarks[k].y / 65536.0;
  const double d = std::hypot(lx - p.x, ly - p.y);
  const double direction = std::atan2(ly - p.y, lx - p.x) * 180 / kPi;
  return LandmarkReading{k, q4(d), angle_of(direction - p.theta)};
}

}  // namespace
}  // namespace turf

#endif  // TURF_TESTS_LOCALIZATION_FIXTURES_HPP
