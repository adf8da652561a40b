// The thesis's error analysis (sec. 5.2) reproduced on the reference geometry.
#include <gtest/gtest.h>

#include <cstdio>

#include "eval/error_analysis.hpp"

namespace turf {
namespace {

// Fig. 5.1: "a one-pixel error stays within 10% of the distance up to about
// 1500 mm" (p = r = 0, posture (80, 75, 125)). The printed camera model, the
// one the thesis computed with, must land near that; the pinhole model has a
// longer focal length, so its reach is longer.
TEST(ErrorAnalysis, OnePixelTenPercentDistance) {
  const double thesis = eval::ten_percent_distance(eval::pixel_shift_errors(CameraKind::thesis, 0.1));
  const double pinhole = eval::ten_percent_distance(eval::pixel_shift_errors(CameraKind::pinhole, 0.1));
  std::printf("  one-pixel error within 10%%: up to %.0f mm (printed model), %.0f mm (pinhole)\n", thesis, pinhole);
  EXPECT_GT(thesis, 1300.0);
  EXPECT_LT(thesis, 1700.0);
  EXPECT_GT(pinhole, thesis);
}

// The errors grow with the distance beyond 200 mm (the thesis's curves are
// monotonic; right below the lens the one-pixel error dips slightly), and
// a leg-height error is negligible near the robot but dominates past 1 m.
TEST(ErrorAnalysis, ErrorsGrowWithDistance) {
  for (const auto& samples : {eval::pixel_shift_errors(CameraKind::pinhole, 0.5),
                              eval::leg_height_errors(CameraKind::pinhole, eval::LegShift::front_legs_down, 2.0, 0.5)}) {
    ASSERT_GT(samples.size(), 20u);
    // The sweep raises the tilt, so the distance grows along it.
    for (std::size_t i = 1; i < samples.size(); ++i) {
      ASSERT_GT(samples[i].distance_mm, samples[i - 1].distance_mm) << i;
      if (samples[i - 1].distance_mm > 200) {
        ASSERT_GE(samples[i].error_mm, samples[i - 1].error_mm) << samples[i].distance_mm;
      }
    }
  }
  const auto legs = eval::leg_height_errors(CameraKind::pinhole, eval::LegShift::right_front_down_left_rear_up, 2.0, 0.5);
  for (const eval::ErrorSample& s : legs) {
    if (s.distance_mm < 300) {
      EXPECT_LT(s.error_mm, 0.05 * s.distance_mm) << s.tilt_deg;
    }
    if (s.distance_mm > 1500) {
      EXPECT_GT(s.error_mm, 0.1 * s.distance_mm) << s.tilt_deg;
    }
  }
}

}  // namespace
}  // namespace turf
