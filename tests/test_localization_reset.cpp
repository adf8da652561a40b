// Sensor Resetting Localization (include/turf/localization.hpp): the
// sensor reset: samples drawn from a reading, and the rules that say how
// many a reading re-places.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ drawing from readings, reset

TEST(Localization, DrawsFromALineReadingReproduceIt) {
  Rng rng{};
  rng_seed(21, &rng);
  const LineReading r{LineKind::wall, q4(500), angle_of(-20)};
  for (int i = 0; i < 200; ++i) {
    Pose p{};
    ASSERT_EQ(draw_from_line(r, 8, &rng, &p), Status::ok);
    EXPECT_TRUE(inside_field(p.x, p.y));
    likelihood_q31 l = 0;
    ASSERT_EQ(line_likelihood(p, r, kDefaultFilterParams, &l), Status::ok);
    EXPECT_GT(l, 0u);  // drawn with the reading's own noise: within 5.66 sd of one wall
  }
  Pose untouched{1, 2, Angle{3}};
  EXPECT_EQ(draw_from_line(LineReading{LineKind::line, q4(100000), Angle{0}}, 8, &rng, &untouched),
            Status::out_of_range);
  EXPECT_EQ(untouched.x, 1);
  // Fuzz finding (tests/fuzz/fuzz_srl.cpp, docs/reliability.md): any number of
  // attempts was taken, so that a call with 2^31 of them ran for minutes.
  const Rng before = rng;
  EXPECT_EQ(draw_from_line(r, kMaxDrawAttempts + 1, &rng, &untouched), Status::invalid_argument);
  EXPECT_EQ(draw_from_landmark(LandmarkReading{0, q4(900), angle_of(35)}, kDefaultFilterParams, 0x7FFFFFFF, &rng,
                               &untouched),
            Status::invalid_argument);
  EXPECT_EQ(rng.s[0], before.s[0]);
  EXPECT_EQ(untouched.x, 1);
  EXPECT_EQ(draw_from_line(r, kMaxDrawAttempts, &rng, &untouched), Status::ok);
}

TEST(Localization, DrawsFromALandmarkReadingReproduceIt) {
  Rng rng{};
  rng_seed(22, &rng);
  // Landmark 0 is outside the field's corner: of the half circle of 900 mm
  // towards the field, about two thirds is inside it.
  const LandmarkReading r{0, q4(900), angle_of(35)};
  int drawn = 0;
  for (int i = 0; i < 200; ++i) {
    Pose p{};
    const Status s = draw_from_landmark(r, kDefaultFilterParams, 8, &rng, &p);
    ASSERT_TRUE(s == Status::ok || s == Status::out_of_range);
    if (s != Status::ok) continue;
    ++drawn;
    EXPECT_TRUE(inside_field(p.x, p.y));
    // The reading from the drawn pose: within the draw's noise (3.49 sd) of the reading.
    const TruePose at{mm_of(p.x), mm_of(p.y), deg_of(p.theta)};
    const LandmarkReading seen = exact_landmark_reading(at, 0);
    EXPECT_NEAR(mm_of(seen.distance), 900, 3.49 * 0.15 * 900 + 0.1);
    EXPECT_NEAR(deg_of(seen.bearing - r.bearing), 0, 3.49 * 5 + 0.01);
  }
  EXPECT_GE(drawn, 198);
}

// The landmark draws run over the half circle towards the field less the ends
// no drawn distance can put inside it: every direction where a distance
// within 1 sd of the read one lands inside the field is drawn (to within 2
// deg: near the extremes only the extreme distances land), for every
// landmark (the mirrored arcs; a cut at the wrong end would take 13 deg or
// more) at a near and a far distance.
TEST(Localization, LandmarkDrawsCoverEveryDirectionThatReachesTheField) {
  for (int k = 0; k < kLandmarkCount; ++k) {
    const double lx = kLandmarks[k].x / 65536.0, ly = kLandmarks[k].y / 65536.0;
    const double toward = ly > 0 ? -90.0 : 90.0;  // the half circle's middle
    const auto relative = [toward](double deg) { return std::remainder(deg - toward, 360.0); };
    for (const double d : {700.0, 1800.0}) {
      const double sd = 0.05 * d;  // kDefaultFilterParams: 5 % (above the 20 mm floor)
      double lo = 90, hi = -90;  // the directions (from the middle) where d +- 1 sd reaches the field
      for (double rel = -90; rel <= 90; rel += 0.25) {
        const double phi = (toward + rel) * kPi / 180;
        for (double r = d - sd; r <= d + sd; r += sd / 8) {
          if (inside_field(q4(lx + r * std::cos(phi)), q4(ly + r * std::sin(phi)))) {
            lo = std::min(lo, rel), hi = std::max(hi, rel);
          }
        }
      }
      ASSERT_LT(lo, hi) << "landmark " << k << " at " << d;
      Rng rng{};
      rng_seed(static_cast<std::uint32_t>(100 + k), &rng);
      double seen_lo = 90, seen_hi = -90;
      for (int i = 0; i < 6000; ++i) {
        Pose p{};
        if (draw_from_landmark(LandmarkReading{k, q4(d), angle_of(0)}, kDefaultFilterParams, kMaxDrawAttempts, &rng,
                               &p) != Status::ok) {
          continue;
        }
        ASSERT_TRUE(inside_field(p.x, p.y));
        const double rel = relative(std::atan2(mm_of(p.y) - ly, mm_of(p.x) - lx) * 180 / kPi);
        seen_lo = std::min(seen_lo, rel), seen_hi = std::max(seen_hi, rel);
      }
      EXPECT_LE(seen_lo, lo + 2) << "landmark " << k << " at " << d << " mm";
      EXPECT_GE(seen_hi, hi - 2) << "landmark " << k << " at " << d << " mm";
    }
  }
}

TEST(Localization, ResetRulesReplaceTheDocumentedCounts) {
  Fixture fx;
  FilterParams thesis = kDefaultFilterParams;
  thesis.line_reset = ResetRule::thesis;
  const LineReading r{LineKind::wall, q4(400), Angle{0}};
  ASSERT_EQ(init_uniform(3, thesis, fx.filter.get()), Status::ok);
  std::int32_t replaced = -1;
  // The thesis: nothing while some particle could have made the reading.
  ASSERT_EQ(reset_from_line(r, WeighResult{10, 1000, 5}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  // Every rule: all when none could.
  ASSERT_EQ(reset_from_line(r, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, kParticleCount);
  EXPECT_EQ(fx.filter->resets, kParticleCount);
  // Lenser: N (1 - mean / threshold), threshold = 0.01 best.
  FilterParams lenser = kDefaultFilterParams;
  lenser.line_reset = ResetRule::lenser;
  ASSERT_EQ(init_uniform(3, lenser, fx.filter.get()), Status::ok);
  const likelihood_q31 best = 6553600;  // threshold (best * 655) >> 16 = 65500
  ASSERT_EQ(reset_from_line(r, WeighResult{16375, best, 100}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, kParticleCount - 100);  // mean / threshold = 1/4
  ASSERT_EQ(reset_from_line(r, WeighResult{65500, best, 100}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  // Never (the default for walls and lines): none, even when no particle
  // could have made the reading; each kind of reading follows its own rule.
  ASSERT_EQ(init_uniform(3, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const ParticleFilter before = *fx.filter;
  ASSERT_EQ(reset_from_line(r, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  EXPECT_EQ(std::memcmp(&before, fx.filter.get(), sizeof before), 0);
  const LandmarkReading seen{0, q4(900), Angle{0}};
  ASSERT_EQ(reset_from_landmark(seen, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_GT(replaced, kParticleCount / 2);  // the landmark's rule (lenser): all but draws outside the field
  // A rule with no name is refused.
  FilterParams bad = kDefaultFilterParams;
  bad.line_reset = static_cast<ResetRule>(7);
  EXPECT_EQ(check_filter_params(bad), Status::invalid_argument);
}

}  // namespace
}  // namespace turf
