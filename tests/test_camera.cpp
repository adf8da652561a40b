// Camera geometry (thesis ch. 3): the fixed-point core against the double
// reference on random cases, and hand-checked cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "reference/camera_geometry.hpp"
#include "sim/random.hpp"
#include "turf/camera.hpp"

namespace turf {
namespace {

using Random = sim::Random;  // splitmix64: the same cases on every ISA

CameraModel model(CameraKind kind) {
  CameraModel m{};
  EXPECT_EQ(make_camera_model(kErs1100Camera, kind, &m), Status::ok);
  return m;
}

// A head angle uniform within [min, max] deg, or (2% of cases) anywhere.
Angle random_angle(Random& rng, std::int32_t min_deg, std::int32_t max_deg) {
  if (rng.integer(0, 49) == 0) return Angle{static_cast<std::uint32_t>(rng.next())};
  return Angle{static_cast<std::uint32_t>(
      rng.integer(angle_from_deg(min_deg).signed_bam(), angle_from_deg(max_deg).signed_bam()))};
}

LegHeights random_legs(Random& rng) {
  const int kind = static_cast<int>(rng.integer(0, 9));
  if (kind == 0) {  // anything, often impossible
    return LegHeights{static_cast<mm_q4>(rng.integer(1, 250 * 16)), static_cast<mm_q4>(rng.integer(1, 250 * 16)),
                      static_cast<mm_q4>(rng.integer(1, 250 * 16))};
  }
  LegHeights legs = kThesisPostures[rng.integer(0, kThesisPostureCount - 1)].legs;
  if (kind >= 3) {  // a posture off by up to 10 mm per leg
    legs.h1 += static_cast<mm_q4>(rng.integer(-160, 160));
    legs.h2 += static_cast<mm_q4>(rng.integer(-160, 160));
    legs.h3 += static_cast<mm_q4>(rng.integer(-160, 160));
  }
  return legs;
}

double wrap_deg(double d) { return d - 360.0 * std::floor(d / 360.0 + 0.5); }

TEST(CameraGeometry, FixedPointMatchesTheReference) {
  const CameraModel models[2] = {model(CameraKind::pinhole), model(CameraKind::thesis)};
  Random rng{20001213};
  constexpr int kCases = 100000, kPointsPerCase = 4;
  std::map<std::string, int> statuses;
  double worst_ground = 0.0, worst_phi = 0.0, worst_far_ratio = 0.0, worst_t3j = 0.0;
  long compared_points = 0, compared_far = 0, compared_phi = 0, status_mismatches = 0;
  for (int c = 0; c < kCases; ++c) {
    const HeadAngles head{random_angle(rng, -90, 45), random_angle(rng, -90, 90), random_angle(rng, -30, 30)};
    const LegHeights legs = random_legs(rng);
    CameraTransform fixed{};
    ref::Transform exact{};
    const Status s_fixed = camera_transform(kErs1100, head, legs, &fixed);
    const Status s_ref = ref::camera_transform(kErs1100, head, legs, &exact);
    ++statuses[std::string("transform ") + status_name(s_fixed)];
    if (s_fixed != s_ref) {
      ++status_mismatches;
      ADD_FAILURE() << "transform: " << status_name(s_fixed) << " vs " << status_name(s_ref) << " case " << c;
      continue;
    }
    if (s_fixed != Status::ok) continue;
    // ground_point_far_error_mm's premise: t31..t33 within 16 * 2^-30.
    for (int j = 0; j < 3; ++j) {
      const double lsb = std::fabs(fixed.r[2][j] * 0x1p-30 - exact.t[2][j]) * 0x1p30;
      worst_t3j = std::fmax(worst_t3j, lsb);
      EXPECT_LE(lsb, 16.0) << "case " << c << " t3" << j + 1;
    }

    Angle phi{0};
    double phi_ref = 0.0;
    const Status p_fixed = image_tilt(fixed, &phi), p_ref = ref::image_tilt(exact, &phi_ref);
    ++statuses[std::string("phi ") + status_name(p_fixed)];
    if (p_fixed != p_ref) {
      ++status_mismatches;
      ADD_FAILURE() << "phi: " << status_name(p_fixed) << " vs " << status_name(p_ref) << " case " << c;
    } else if (p_fixed == Status::ok) {
      const double diff = std::fabs(wrap_deg(angle_to_deg_q16(phi) / 65536.0 - phi_ref));
      worst_phi = std::fmax(worst_phi, diff);
      ++compared_phi;
      EXPECT_LE(diff, 0.01) << "case " << c;
    }

    const CameraKind kind = c % 2 ? CameraKind::thesis : CameraKind::pinhole;
    for (int k = 0; k < kPointsPerCase; ++k) {
      const auto x = static_cast<subpx_q8>(rng.integer(-256, 87 * 256 + 256));
      const auto y = static_cast<subpx_q8>(rng.integer(-256, 59 * 256 + 256));
      GroundPoint g{};
      double gx = 0.0, gy = 0.0;
      const Status g_fixed = ground_point(fixed, models[c % 2], x, y, &g);
      const Status g_ref = ref::ground_point(exact, kErs1100Camera, kind, x / 256.0, y / 256.0, &gx, &gy);
      ++statuses[std::string("ground ") + status_name(g_fixed)];
      if (g_fixed != g_ref) {
        ++status_mismatches;
        ADD_FAILURE() << "ground: " << status_name(g_fixed) << " vs " << status_name(g_ref) << " case " << c;
        continue;
      }
      if (g_fixed != Status::ok) continue;
      const double error = std::hypot(g.x / 16.0 - gx, g.y / 16.0 - gy), range = std::hypot(gx, gy);
      if (range <= 3000.0) {
        worst_ground = std::fmax(worst_ground, error);
        ++compared_points;
        EXPECT_LE(error, 0.1) << "case " << c << " point " << x << "," << y;
      } else {  // far away the error grows as r^2 (finding 7 of docs/reliability.md)
        const double far = ref::ground_point_far_error_mm(range, exact.t[2][3]);
        worst_far_ratio = std::fmax(worst_far_ratio, (error - 0.1) / far);
        ++compared_far;
        EXPECT_LE(error, 0.1 + far) << "case " << c << " point " << x << "," << y << " at " << range << " mm";
      }
    }
  }
  std::printf("  %d cases: %ld ground points within 3 m compared, worst |fixed - reference| %.4f mm;\n"
              "  %ld beyond, worst (error - 0.1 mm) / ground_point_far_error_mm %.3f; t31..t33 within %.2f * 2^-30;\n"
              "  %ld image tilts compared, worst %.2e deg; %ld status mismatches\n",
              kCases, compared_points, worst_ground, compared_far, worst_far_ratio, worst_t3j, compared_phi, worst_phi,
              status_mismatches);
  for (const auto& kv : statuses) std::printf("    %-32s %d\n", kv.first.c_str(), kv.second);
  EXPECT_GT(compared_points, 100000);
  EXPECT_GT(compared_phi, 50000);
}

// Finding 7 of docs/reliability.md (the robots fuzz target): looking 5 deg up
// in posture forward2 (table 3.1), the image's top rows meet the field hundreds of
// metres away (and the top row kilometres), where the core was 0.53 mm off
// the reference at 381 m: within ground_point_far_error_mm, not within the
// 0.1 mm that holds inside 3 m.
TEST(CameraGeometry, FarGroundPointsWithinTheirBound) {
  const CameraModel m = model(CameraKind::pinhole);
  const HeadAngles head{angle_from_deg(5), Angle{0}, Angle{0}};
  const LegHeights legs{80 * kMmOne, 75 * kMmOne, 125 * kMmOne};  // forward2
  CameraTransform t{};
  ref::Transform exact{};
  ASSERT_EQ(camera_transform(kErs1100, head, legs, &t), Status::ok);
  ASSERT_EQ(ref::camera_transform(kErs1100, head, legs, &exact), Status::ok);
  double farthest = 0.0, worst = 0.0, worst_at = 0.0;
  int compared = 0;
  for (subpx_q8 y = -128; y <= 59 * 256 + 128; y += 64) {
    for (subpx_q8 x = -128; x <= 87 * 256 + 128; x += 64) {
      GroundPoint g{};
      double gx = 0.0, gy = 0.0;
      const Status s = ground_point(t, m, x, y, &g);
      ASSERT_EQ(s, ref::ground_point(exact, kErs1100Camera, CameraKind::pinhole, x / 256.0, y / 256.0, &gx, &gy))
          << x << "," << y;
      if (s != Status::ok) continue;
      const double range = std::hypot(gx, gy);
      farthest = std::fmax(farthest, range);
      ++compared;
      const double error = std::hypot(g.x / 16.0 - gx, g.y / 16.0 - gy);
      if (error > worst) {
        worst = error;
        worst_at = range;
      }
      EXPECT_LE(error, 0.1 + ref::ground_point_far_error_mm(range, exact.t[2][3])) << x << "," << y << " at " << range
                                                                                 << " mm";
    }
  }
  std::printf("  %d points, the farthest %.0f m; worst |fixed - reference| %.3f mm at %.0f m\n", compared,
              farthest / 1000.0, worst, worst_at / 1000.0);
  EXPECT_GT(compared, 20000);
  EXPECT_GT(farthest, 300000.0) << "the scene no longer reaches the far field";
}

// Level body, camera straight down (tilt -90): the lens is at body
// (l2 + l4, 0, l3 - l1) = (60, 0, -5) mm, i.e. 75 mm above the field at
// robot (0, 60); the image centre lands right below it, and image right /
// image up are robot +x / +y, scaled by the height times the slopes.
TEST(CameraGeometry, CameraStraightDown) {
  const LegHeights level{80 * kMmOne, 80 * kMmOne, 80 * kMmOne};
  const HeadAngles head{angle_from_deg(-90), Angle{0}, Angle{0}};
  CameraTransform t{};
  ASSERT_EQ(camera_transform(kErs1100, head, level, &t), Status::ok);
  EXPECT_NEAR(t.t[2] / 65536.0, 75.0, 1e-4);
  for (CameraKind kind : {CameraKind::pinhole, CameraKind::thesis}) {
    const CameraModel m = model(kind);
    const double ku = kind == CameraKind::pinhole ? std::tan(26.5 * M_PI / 180) / 43.5 : std::tan(53 * M_PI / 180) / 87;
    const double kv = kind == CameraKind::pinhole ? std::tan(20.5 * M_PI / 180) / 29.5 : std::tan(41 * M_PI / 180) / 59;
    GroundPoint g{};
    ASSERT_EQ(ground_point(t, m, m.cx, m.cy, &g), Status::ok);
    EXPECT_NEAR(g.x / 16.0, 0.0, 1.0 / 16);
    EXPECT_NEAR(g.y / 16.0, 60.0, 1.0 / 16);
    ASSERT_EQ(ground_point(t, m, m.cx + 10 * 256, m.cy - 5 * 256, &g), Status::ok);
    EXPECT_NEAR(g.x / 16.0, 75.0 * 10 * ku, 1.0 / 16);
    EXPECT_NEAR(g.y / 16.0, 60.0 + 75.0 * 5 * kv, 1.0 / 16);
  }
  Angle phi{0};
  EXPECT_EQ(image_tilt(t, &phi), Status::camera_vertical);
  ref::Transform r{};
  ASSERT_EQ(ref::camera_transform(kErs1100, head, level, &r), Status::ok);
  double phi_ref = 0;
  EXPECT_EQ(ref::image_tilt(r, &phi_ref), Status::camera_vertical);
}

// Level body, level camera: the centre row is the horizon. Its rays are
// parallel to the field, the rows above it never reach the field in front,
// the rows below do; the image is upright (phi = 0).
TEST(CameraGeometry, LevelCameraHorizonRow) {
  const LegHeights level{80 * kMmOne, 80 * kMmOne, 80 * kMmOne};
  CameraTransform t{};
  ASSERT_EQ(camera_transform(kErs1100, HeadAngles{Angle{0}, Angle{0}, Angle{0}}, level, &t), Status::ok);
  const CameraModel m = model(CameraKind::pinhole);
  GroundPoint g{};
  for (subpx_q8 x = 0; x <= 87 * 256; x += 29 * 64) {
    EXPECT_EQ(ground_point(t, m, x, m.cy, &g), Status::ray_parallel) << x;
    EXPECT_EQ(ground_point(t, m, x, m.cy - 1, &g), Status::behind_camera) << x;
    EXPECT_EQ(ground_point(t, m, x, m.cy + 256, &g), Status::ok) << x;
  }
  Angle phi{1};
  ASSERT_EQ(image_tilt(t, &phi), Status::ok);
  EXPECT_EQ(phi.bam, 0u);
}

// Legs symmetric left/right (alpha = 0): panning left by p and looking at
// (x, y) mirrors panning right by p and looking at (x_m - x, y).
TEST(CameraGeometry, SymmetricPanMirrorsPoints) {
  LegHeights turn{};
  ASSERT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "turn1", &turn), Status::ok);
  const CameraModel m = model(CameraKind::pinhole);
  for (std::int32_t pan : {5, 17, 30, 60}) {
    CameraTransform left{}, right{};
    ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-25), angle_from_deg(pan), Angle{0}}, turn, &left),
              Status::ok);
    ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-25), angle_from_deg(-pan), Angle{0}}, turn, &right),
              Status::ok);
    Angle phi_l{0}, phi_r{0};
    ASSERT_EQ(image_tilt(left, &phi_l), Status::ok);
    ASSERT_EQ(image_tilt(right, &phi_r), Status::ok);
    EXPECT_LE(std::abs((phi_l + phi_r).signed_bam()), 64) << "phi mirrors too";
    for (subpx_q8 x : {0, 1000, 11136, 15000, 22272}) {
      for (subpx_q8 y : {7552, 10000, 15104}) {
        GroundPoint a{}, b{};
        ASSERT_EQ(ground_point(left, m, x, y, &a), Status::ok);
        ASSERT_EQ(ground_point(right, m, 87 * 256 - x, y, &b), Status::ok);
        EXPECT_LE(std::abs(a.x + b.x), 1) << pan << " " << x << " " << y;
        EXPECT_LE(std::abs(a.y - b.y), 1) << pan << " " << x << " " << y;
      }
    }
  }
}

TEST(CameraGeometry, StatusesForBadInput) {
  const LegHeights forward{80 * kMmOne, 75 * kMmOne, 125 * kMmOne};
  CameraTransform t{};
  EXPECT_EQ(camera_transform(kErs1100, {angle_from_deg(50), Angle{0}, Angle{0}}, forward, &t),
            Status::joint_out_of_range);
  EXPECT_EQ(camera_transform(kErs1100, {Angle{0}, angle_from_deg(-91), Angle{0}}, forward, &t),
            Status::joint_out_of_range);
  EXPECT_EQ(camera_transform(kErs1100, {Angle{0}, Angle{0}, angle_from_deg(31)}, forward, &t),
            Status::joint_out_of_range);
  EXPECT_EQ(camera_transform(kErs1100, {}, LegHeights{0, 75 * kMmOne, 125 * kMmOne}, &t), Status::invalid_argument);
  EXPECT_EQ(camera_transform(kErs1100, {}, LegHeights{80 * kMmOne, 75 * kMmOne, 401 * kMmOne}, &t),
            Status::invalid_argument);
  // h1 - h2 = W1: alpha = 1.
  EXPECT_EQ(camera_transform(kErs1100, {}, LegHeights{170 * kMmOne, 85 * kMmOne, 170 * kMmOne}, &t),
            Status::impossible_posture);
  // alpha^2 + beta^2 > 1.
  EXPECT_EQ(camera_transform(kErs1100, {}, LegHeights{200 * kMmOne, 140 * kMmOne, 90 * kMmOne}, &t),
            Status::impossible_posture);
  EXPECT_EQ(camera_transform(kErs1100, {}, forward, nullptr), Status::invalid_argument);

  ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-20), Angle{0}, Angle{0}}, forward, &t), Status::ok);
  const CameraTransform before = t;
  const CameraModel m = model(CameraKind::pinhole);
  GroundPoint g{123, 456};
  EXPECT_EQ(ground_point(t, m, -129, 100, &g), Status::outside_image);
  EXPECT_EQ(ground_point(t, m, 100, 59 * 256 + 129, &g), Status::outside_image);
  EXPECT_EQ(g.x, 123);
  EXPECT_EQ(g.y, 456);
  EXPECT_EQ(ground_point(t, m, 100, 100, nullptr), Status::invalid_argument);
  EXPECT_EQ(ground_point(t, m, -128, -128, &g), Status::ok) << "the image's outer corner is inside";
  CameraTransform sunk = t;
  sunk.t[2] = 0;
  EXPECT_EQ(ground_point(sunk, m, 100, 100, &g), Status::camera_below_ground);
  EXPECT_EQ(image_tilt(t, nullptr), Status::invalid_argument);
  EXPECT_EQ(std::memcmp(&before, &t, sizeof t), 0);

  // Looking backwards: pan 90 deg and tilt -90 with the body pitched down at
  // the front tips the optical axis past the vertical.
  ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-90), Angle{0}, Angle{0}}, forward, &t), Status::ok);
  Angle phi{0};
  EXPECT_EQ(image_tilt(t, &phi), Status::looking_backwards);

  CameraModel bad{};
  EXPECT_EQ(make_camera_model(CameraConstants{88, 60, 0, 41}, CameraKind::pinhole, &bad), Status::invalid_argument);
  EXPECT_EQ(make_camera_model(CameraConstants{88, 60, 70, 41}, CameraKind::thesis, &bad), Status::invalid_argument);
  EXPECT_EQ(make_camera_model(CameraConstants{1, 60, 53, 41}, CameraKind::pinhole, &bad), Status::invalid_argument);
  EXPECT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, nullptr), Status::invalid_argument);
  // Fuzz finding: the optical axis exactly sideways (pan -90, tilt -90) has
  // t21 = 0, which libm leaves at -2e-17; the reference called it looking
  // backwards, the core (t21 rounded to q30) not.
  const LegHeights odd{1, 257, 641};
  ref::Transform exact{};
  ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-90), angle_from_deg(-90), angle_from_deg_q16(-983510)}, odd, &t),
            Status::ok);
  ASSERT_EQ(ref::camera_transform(kErs1100, {angle_from_deg(-90), angle_from_deg(-90), angle_from_deg_q16(-983510)}, odd,
                                  &exact),
            Status::ok);
  double phi_ref = 0.0;
  EXPECT_EQ(image_tilt(t, &phi), ref::image_tilt(exact, &phi_ref));
  // Fuzz finding (tests/fuzz/fuzz_camera.cpp, docs/reliability.md): a kind
  // with no name was taken, and modelled as the thesis's.
  CameraModel untouched{};
  untouched.width = 7;
  EXPECT_EQ(make_camera_model(kErs1100Camera, static_cast<CameraKind>(2), &untouched), Status::invalid_argument);
  EXPECT_EQ(untouched.width, 7);
}

TEST(CameraGeometry, PostureTable) {
  LegHeights legs{};
  ASSERT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "forward2", &legs), Status::ok);
  EXPECT_EQ(legs.h1, 80 * kMmOne);
  EXPECT_EQ(legs.h2, 75 * kMmOne);
  EXPECT_EQ(legs.h3, 125 * kMmOne);
  EXPECT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "forward", &legs), Status::unknown_posture);
  EXPECT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "forward22", &legs), Status::unknown_posture);
  EXPECT_EQ(find_posture(kThesisPostures, kThesisPostureCount, nullptr, &legs), Status::invalid_argument);
  // A caller's own table extends the thesis's.
  const Posture mine[] = {kThesisPostures[0], {"sit", {40 * kMmOne, 40 * kMmOne, 30 * kMmOne}}};
  ASSERT_EQ(find_posture(mine, 2, "sit", &legs), Status::ok);
  EXPECT_EQ(legs.h3, 30 * kMmOne);
}

TEST(CameraGeometry, CameraModelSlopes) {
  const CameraModel pinhole = model(CameraKind::pinhole), thesis = model(CameraKind::thesis);
  EXPECT_EQ(pinhole.cx, 11136);  // 43.5 px
  EXPECT_EQ(pinhole.cy, 7552);   // 29.5 px
  EXPECT_NEAR(pinhole.ku_q36 / 68719476736.0, std::tan(26.5 * M_PI / 180) / 43.5, 1e-10);
  EXPECT_NEAR(pinhole.kv_q36 / 68719476736.0, std::tan(20.5 * M_PI / 180) / 29.5, 1e-10);
  EXPECT_NEAR(thesis.ku_q36 / 68719476736.0, std::tan(53.0 * M_PI / 180) / 87, 1e-10);
  EXPECT_NEAR(thesis.kv_q36 / 68719476736.0, std::tan(41.0 * M_PI / 180) / 59, 1e-10);
}

}  // namespace
}  // namespace turf
