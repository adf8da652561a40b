// Number formats, the rounding rule, and angle conversions (fixed.hpp, angle.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/status.hpp"

namespace turf {
namespace {

TEST(Rounding, NearestWithTiesTowardPlusInfinity) {
  EXPECT_EQ(round_shift(3, 1), 2);    // 1.5 -> 2
  EXPECT_EQ(round_shift(-3, 1), -1);  // -1.5 -> -1
  EXPECT_EQ(round_shift(-1, 1), 0);   // -0.5 -> 0
  EXPECT_EQ(round_shift(-5, 2), -1);  // -1.25 -> -1
  EXPECT_EQ(round_shift(-7, 2), -2);  // -1.75 -> -2
  EXPECT_EQ(round_shift32(5, 1), 3);
  EXPECT_EQ(round_shift32(-5, 1), -2);
  for (std::int64_t v = -1000; v <= 1000; ++v) {
    ASSERT_EQ(round_shift(v, 3), static_cast<std::int64_t>(std::floor(static_cast<double>(v) / 8.0 + 0.5))) << v;
  }
}

TEST(Rounding, MulQ30) {
  EXPECT_EQ(mul_q30(kQ30One, kQ30One), kQ30One);
  EXPECT_EQ(mul_q30(kQ30One / 2, -kQ30One), -kQ30One / 2);
  EXPECT_EQ(mul_q30(3, kQ30One / 2), 2);    // 1.5 -> 2
  EXPECT_EQ(mul_q30(-3, kQ30One / 2), -1);  // -1.5 -> -1
}

TEST(Bits, Clz32AndAbs) {
  EXPECT_EQ(clz32(0), 32);
  for (int b = 0; b < 32; ++b) {
    ASSERT_EQ(clz32(1u << b), 31 - b);
    ASSERT_EQ(clz32((1u << b) | 1u), 31 - b);
  }
  EXPECT_EQ(abs_u32(INT32_MIN), 0x80000000u);
  EXPECT_EQ(abs_u32(-7), 7u);
  EXPECT_EQ(abs_u32(INT32_MAX), 0x7FFFFFFFu);
}

TEST(Angles, ExactConstants) {
  EXPECT_EQ(angle_from_deg(90), kAngleQuarterTurn);
  EXPECT_EQ(angle_from_deg(180), kAngleHalfTurn);
  EXPECT_EQ(angle_from_deg(-180), kAngleHalfTurn);
  EXPECT_EQ(angle_from_deg(360).bam, 0u);
  EXPECT_EQ(angle_from_deg(-90), -kAngleQuarterTurn);
  EXPECT_EQ(angle_from_deg(45).bam, 0x20000000u);
  static_assert(angle_from_deg(90) == kAngleQuarterTurn, "usable at compile time");
}

TEST(Angles, WrapAroundIsFree) {
  EXPECT_EQ(angle_from_deg(170) + angle_from_deg(20), angle_from_deg(-170));
  EXPECT_EQ(angle_to_deg_q16(angle_from_deg(-170) - angle_from_deg(20)), 170 * 65536);
  EXPECT_EQ(Angle{0x80000000u}.signed_bam(), INT32_MIN);
  EXPECT_EQ(Angle{0xFFFFFFFFu}.signed_bam(), -1);
}

TEST(Angles, DegreesConversionIsCorrectlyRounded) {
  for (std::int64_t d = -(400 << 16); d <= (400 << 16); d += 997) {
    const auto deg_q16 = static_cast<std::int32_t>(d);
    const double exact = std::floor(static_cast<double>(deg_q16) * 8192.0 / 45.0 + 0.5);
    const double wrapped = exact - 4294967296.0 * std::floor(exact / 4294967296.0);
    ASSERT_EQ(static_cast<double>(angle_from_deg_q16(deg_q16).bam), wrapped) << deg_q16;
  }
  EXPECT_EQ(angle_from_deg_q16(INT32_MIN).bam, angle_from_deg_q16(INT32_MIN % (360 * 65536)).bam);
}

TEST(Angles, ToDegreesIsInTheThesisRange) {
  for (std::uint64_t b = 0; b < (1ull << 32); b += 0x100001ull) {
    const Angle a{static_cast<std::uint32_t>(b)};
    const std::int32_t deg = angle_to_deg_q16(a);
    ASSERT_GT(deg, -180 * 65536);
    ASSERT_LE(deg, 180 * 65536);
    // Round trip within half a q16 unit of degrees (91 binary units).
    const std::int32_t back = (angle_from_deg_q16(deg) - a).signed_bam();
    ASSERT_LE(std::abs(back), 92) << b;
  }
  EXPECT_EQ(angle_to_deg_q16(Angle{0x80000001u}), 180 * 65536);  // -179.99999992 rounds to -180 -> 180
}

TEST(Status, EveryCodeHasADistinctName) {
  const Status all[] = {Status::ok,
                        Status::division_by_zero,
                        Status::overflow,
                        Status::domain_error,
                        Status::invalid_argument,
                        Status::joint_out_of_range,
                        Status::impossible_posture,
                        Status::unknown_posture,
                        Status::outside_image,
                        Status::camera_below_ground,
                        Status::ray_parallel,
                        Status::behind_camera,
                        Status::looking_backwards,
                        Status::camera_vertical,
                        Status::bad_frame_header,
                        Status::wrong_frame_size,
                        Status::truncated_frame,
                        Status::no_segment,
                        Status::out_of_range,
                        Status::degenerate_segment,
                        Status::clipped_by_border,
                        Status::too_few_pixels,
                        Status::bands_disagree,
                        Status::too_short};
  for (Status a : all) {
    ASSERT_NE(status_name(a), nullptr);
    for (Status b : all) {
      if (a != b) {
        EXPECT_STRNE(status_name(a), status_name(b));
      }
    }
  }
  EXPECT_STREQ(status_name(Status::ok), "ok");
  EXPECT_STREQ(status_name(Status::behind_camera), "behind_camera");
  EXPECT_STREQ(status_name(static_cast<Status>(200)), "unknown_status");
}

}  // namespace
}  // namespace turf
