// What the differential tests of Sensor Resetting Localization share
// (tests/test_localization_differential*.cpp): the formats exactly, the
// generator's draws as uniform and normal deviates, the filter on the heap, and
// the scenarios: true poses and the readings made from them.
//
// The helpers stand in the anonymous namespace the tests stand in, as they did
// when each suite was one file: every test file has its own copy.
#ifndef TURF_TESTS_LOCALIZATION_DIFFERENTIAL_FIXTURES_HPP
#define TURF_TESTS_LOCALIZATION_DIFFERENTIAL_FIXTURES_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "reference/localization.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

#if defined(__mips__)
constexpr int kStride = 5;  // qemu is 20-50 times slower
#else
constexpr int kStride = 1;
#endif

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwo31 = 2147483648.0;
constexpr double kTwo32 = 4294967296.0;

inline mm_q4 q4(double mm) { return static_cast<mm_q4>(std::floor(mm * 16 + 0.5)); }
inline Angle angle_of(double deg) { return Angle{ref::bam_of(deg)}; }
inline double uniform(Rng* r) { return rng_next(r) / kTwo32; }
inline double uniform(Rng* r, double lo, double hi) { return lo + (hi - lo) * uniform(r); }
inline double normal(Rng* r) { return gauss_q12(r) / 4096.0; }

struct Fixture {
  std::unique_ptr<ParticleFilter> filter = std::make_unique<ParticleFilter>();
  std::unique_ptr<FilterWorkspace> workspace = std::make_unique<FilterWorkspace>();
};

// ------------------------------------------------------------------ scenarios

// A true pose inside the field, 100 mm from its edges.
inline ref::PoseD random_truth(Rng* r) {
  for (;;) {
    const double x = uniform(r, -1300, 1300), y = uniform(r, -800, 800);
    if (std::fabs(x) + std::fabs(y) <= 1850) return ref::PoseD{x, y, uniform(r, -180, 180)};
  }
}

// The candidates of a kind, as eq. 4.3.16-4.3.18.
inline void candidates(LineKind kind, int* first, int* count) {
  *first = kind == LineKind::line ? 8 : 0;
  *count = kind == LineKind::wall ? 8 : kind == LineKind::line ? 3 : kFieldLineCount;
}

// A reading of a line of `kind` seen from the truth: one in front of the
// robot (|zeta| < 80 deg) within 2.5 m if any, else the nearest; lambda and
// zeta with the noise of eq. 4.3.12-4.3.13 when `noisy`.
inline LineReading line_reading(const ref::PoseD& truth, LineKind kind, bool noisy, Rng* r) {
  int first = 0, count = 0;
  candidates(kind, &first, &count);
  std::vector<int> visible;
  int nearest = first;
  for (int j = first; j < first + count; ++j) {
    const ref::CandidateD c = ref::line_candidate(truth, j);
    if (c.lambda_j < 2500 && std::fabs(ref::wrap_deg(c.zeta_j)) < 80) visible.push_back(j);
    if (c.lambda_j < ref::line_candidate(truth, nearest).lambda_j) nearest = j;
  }
  const int j = visible.empty() ? nearest
                                : visible[static_cast<std::size_t>(rng_below(r, static_cast<std::uint32_t>(visible.size())))];
  const ref::CandidateD c = ref::line_candidate(truth, j);
  const ref::LineSigmaD s = ref::line_sigma(c.lambda_j);
  const double lambda = std::max(0.0, c.lambda_j + (noisy ? normal(r) * s.lambda : 0.0));
  const double zeta = c.zeta_j + (noisy ? normal(r) * s.zeta : 0.0);
  return LineReading{kind, q4(lambda), angle_of(zeta)};
}

// A landmark reading with the landmark model's noise (FilterParams) when `noisy`.
inline LandmarkReading landmark_reading(const ref::PoseD& truth, int k, const FilterParams& p, bool noisy, Rng* r) {
  const double lx = kLandmarks[k].x / 65536.0, ly = kLandmarks[k].y / 65536.0;
  const double d = std::hypot(lx - truth.x, ly - truth.y);
  const double bearing = std::atan2(ly - truth.y, lx - truth.x) * 180 / kPi - truth.theta;
  const double sd = std::max(p.landmark_distance_sd / 65536.0 * d, p.landmark_distance_sd_min / 16.0);
  const double sb = p.landmark_bearing_sd_deg_q16 / 65536.0;
  return LandmarkReading{k, q4(d + (noisy ? normal(r) * sd : 0.0)), angle_of(bearing + (noisy ? normal(r) * sb : 0.0))};
}

}  // namespace
}  // namespace turf

#endif  // TURF_TESTS_LOCALIZATION_DIFFERENTIAL_FIXTURES_HPP
