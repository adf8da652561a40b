// The wall/line observation of very short segments against the reference:
// the cases of fuzz findings 6, 8, 9 and 10 (docs/reliability.md), replayed from
// their class, as their inputs were not kept. Each came from a lens less than
// 1 mm above the field (raw leg heights, the body pitched onto its front
// legs), where a pixel or less in the image is a fraction of a millimetre on
// the field: a line through the robot's origin (8), a segment whose endpoints
// meet the field at one grid point (9), a segment 0.5 mm long whose lambda
// moves by the endpoints' turn times their distance (10; its zeta, 6). The thesis's
// parameters (no minimum length) let such segments through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "lines_observation_bounds.hpp"
#include "reference/camera_geometry.hpp"
#include "reference/lines.hpp"
#include "sim/random.hpp"
#include "turf/camera.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

#if defined(__mips__)
constexpr int kLowLenses = 40;  // under qemu: a fifth
#else
constexpr int kLowLenses = 200;
#endif
constexpr int kSegmentsPerLens = 200;

TEST(LinesShortSegments, ObservationsWithinTheirBoundsFromALensJustAboveTheField) {
  sim::Random rng{20001208};
  long lenses = 0, tried = 0, compared = 0, length_decisions = 0, flipped = 0, beyond_corpus_bound = 0,
       zeta_beyond = 0;
  long failures = 0;
  const LineParams& params = kThesisLineParams;
  while (lenses < kLowLenses) {
    ++tried;
    ASSERT_LT(tried, 2000000) << "too few low lenses";
    const CameraKind kind = tried % 2 ? CameraKind::thesis : CameraKind::pinhole;
    const HeadAngles head = head_angles_from_deg_q16(static_cast<std::int32_t>(rng.integer(-45 * 65536, 5 * 65536)),
                                                     static_cast<std::int32_t>(rng.integer(-90 * 65536, 90 * 65536)),
                                                     static_cast<std::int32_t>(rng.integer(-30 * 65536, 30 * 65536)));
    const LegHeights legs{static_cast<mm_q4>(rng.integer(16, 3200)), static_cast<mm_q4>(rng.integer(16, 3200)),
                          static_cast<mm_q4>(rng.integer(16, 3200))};
    CameraTransform t{};
    ref::Transform exact{};
    CameraModel model{};
    if (camera_transform(kErs1100, head, legs, &t) != Status::ok || t.t[2] <= 0 || t.t[2] >= kQ16One) continue;  // mm_q16
    ASSERT_EQ(ref::camera_transform(kErs1100, head, legs, &exact), Status::ok);
    ASSERT_EQ(make_camera_model(kErs1100Camera, kind, &model), Status::ok);
    ++lenses;  // the lens below 1 mm
    for (int k = 0; k < kSegmentsPerLens; ++k) {
      // A segment of 1/16 px to 4 px anywhere in the image, in any direction.
      const double a = rng.uniform() * 2 * M_PI, len = std::exp(std::log(1.0 / 16) + rng.uniform() * std::log(64.0));
      LineSegment seg{};
      seg.x0 = static_cast<subpx_q8>(rng.integer(0, 87 * 256));
      seg.y0 = static_cast<subpx_q8>(rng.integer(0, 59 * 256));
      seg.x1 = static_cast<subpx_q8>(std::lround(seg.x0 + len * 256 * std::cos(a)));
      seg.y1 = static_cast<subpx_q8>(std::lround(seg.y0 + len * 256 * std::sin(a)));
      if (seg.x1 < -128 || seg.x1 > 87 * 256 + 128 || seg.y1 < -128 || seg.y1 > 59 * 256 + 128) continue;
      seg.m = static_cast<std::int32_t>(std::lround((a * 180 / M_PI + 90) / 2)) % kHoughAngles;
      seg.bright = 1;
      ref::SegmentD d{};
      d.x0 = seg.x0 / 256.0, d.y0 = seg.y0 / 256.0, d.x1 = seg.x1 / 256.0, d.y1 = seg.y1 / 256.0;
      d.m = seg.m, d.bright = seg.bright;
      LineObservation o{};
      (void)observe_segment(seg, t, model, params, &o);
      const ref::ObservationD qo = ref::observe(d, exact, kErs1100Camera, kind, params, ref::Flavour::reference);
      const testing::ObservationComparison c = testing::compare_observation(o, qo, params);
      length_decisions += c.length_decision_differs;
      flipped += c.normals_differ;
      beyond_corpus_bound += c.compared && c.lambda_error_mm > 0.5;
      zeta_beyond += c.compared && c.zeta_error_deg > 0.05;
      compared += c.compared;
      if (!c.within() && ++failures <= 5) {
        ADD_FAILURE() << "lens " << t.t[2] / 65536.0 << " mm, segment (" << seg.x0 << "," << seg.y0 << ")-(" << seg.x1
                      << "," << seg.y1 << "): statuses " << status_name(o.status) << " / " << status_name(qo.status)
                      << ", lambda off " << c.lambda_error_mm << " of " << c.lambda_bound_mm << " mm, zeta off "
                      << c.zeta_error_deg << " of " << c.zeta_bound_deg << " deg";
      }
    }
  }
  std::printf("  %ld lenses below 1 mm (of %ld states), %ld observations compared: %ld length decisions that may "
              "and do differ (finding 9), %ld lines through the origin taken with the other normal (8), %ld lambdas "
              "beyond the corpus's 0.5 mm (10) and %ld zetas beyond its 0.05 deg (6), within the endpoints' turn\n",
              lenses, tried, compared, length_decisions, flipped, beyond_corpus_bound, zeta_beyond);
  EXPECT_EQ(failures, 0);
  // Each finding's case occurs, so each exception of the bounds is exercised.
  EXPECT_GT(length_decisions, 0);
  EXPECT_GT(flipped, 0);
  EXPECT_GT(beyond_corpus_bound, 0);
  EXPECT_GT(zeta_beyond, 0);
  EXPECT_GT(compared, kLowLenses * kSegmentsPerLens / 4);
}

}  // namespace
}  // namespace turf
