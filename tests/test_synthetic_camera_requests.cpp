// The synthetic camera (src/sim): what a render request's parts do: the
// seed (determinism), the scenarios' set-ups, the camera-effect knobs, the
// scene's green person, and refused camera states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/colors.hpp"
#include "sim/corpus.hpp"
#include "sim/render.hpp"
#include "sim/side_file.hpp"
#include "synthetic_camera_fixtures.hpp"

namespace turf {
namespace sim {
namespace {

TEST(SyntheticCamera, SameSeedSameBytes) {
  const std::vector<CorpusFrame> a = corpus_frames(11, RenderSettings::thesis_conditions());
  const std::vector<CorpusFrame> b = corpus_frames(11, RenderSettings::thesis_conditions());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GE(a.size(), 2000u);
  for (std::size_t i = 0; i < a.size(); i += 677) {
    Frame fa{}, fb{};
    Truth ta, tb;
    std::string error;
    ASSERT_TRUE(render(a[i].request, &fa, &ta, &error));
    ASSERT_TRUE(render(b[i].request, &fb, &tb, &error));
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(std::memcmp(&fa, &fb, sizeof fa), 0) << a[i].name;
    EXPECT_EQ(host::dump_json(sidecar_json(a[i].request, ta)), host::dump_json(sidecar_json(b[i].request, tb))) << a[i].name;
  }
  // Another seed, other noise.
  RenderRequest r = a[0].request;
  r.seed += 1;
  Frame f0{}, f1{};
  Truth t0, t1;
  std::string error;
  ASSERT_TRUE(render(a[0].request, &f0, &t0, &error));
  ASSERT_TRUE(render(r, &f1, &t1, &error));
  EXPECT_NE(std::memcmp(&f0, &f1, sizeof f0), 0);
}

// The scenarios put the thesis's features where the thesis had them.
TEST(SyntheticCamera, ScenarioTruthMatchesTheSetUps) {
  const auto lambda_zeta = [](const Truth& t, const char* name, double* lambda, double* zeta) {
    for (const TruthLine& l : t.lines) {
      if (l.name == name) {
        *lambda = l.edges[0].lambda_mm;
        *zeta = l.edges[0].zeta_deg;
        return true;
      }
    }
    return false;
  };
  int checked = 0;
  for (const CorpusFrame& f : corpus_frames(5, RenderSettings::clean())) {
    if (f.name != "line400_t-15_p+00" && f.name != "touch_d0700_t+15_p+00" && f.name != "robot_d0500_t-15_p+00") {
      continue;
    }
    Frame frame{};
    Truth truth;
    std::string error;
    ASSERT_TRUE(render(f.request, &frame, &truth, &error));
    double lambda = 0, zeta = 0;
    if (f.scenario == "line400") {
      ASSERT_TRUE(lambda_zeta(truth, "penalty line 1", &lambda, &zeta));
      EXPECT_NEAR(lambda, 400, 1e-6);
      EXPECT_NEAR(zeta, -30, 1e-6);
    } else if (f.scenario == "touch") {
      ASSERT_TRUE(lambda_zeta(truth, "touch line 1", &lambda, &zeta));
      EXPECT_NEAR(lambda, 700, 1e-6);
      EXPECT_NEAR(zeta, 0, 1e-6);
      for (const TruthLine& l : truth.lines) EXPECT_NE(l.kind, "line") << "the thesis removed the painted lines";
    } else {
      ASSERT_EQ(truth.robots.size(), 1u);
      EXPECT_NEAR(truth.robots[0].contact_robot_mm[1], 500, 1e-6);
      EXPECT_TRUE(truth.robots[0].contact_in_image);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(SyntheticCamera, KnobsDoWhatTheySay) {
  RenderRequest req = line400(-30, 0, RenderSettings::clean());
  Frame clean{};
  Truth t_clean;
  std::string error;
  ASSERT_TRUE(render(req, &clean, &t_clean, &error));
  EXPECT_EQ(t_clean.actual.tilt_deg, -30.0) << "--clean: the encoders are exact";
  EXPECT_EQ(t_clean.actual.legs_mm[0], 80.0) << "--clean: the legs are the table's";
  // Far from the line, a clean carpet pixel is exactly the carpet's colour.
  EXPECT_EQ(clean.y[59][0], 63);
  EXPECT_EQ(clean.c[59][0], kCdtDarkGreen);

  req.settings = RenderSettings::thesis_conditions();
  double sum = 0, sum2 = 0;
  int carpet = 0, flipped = 0;
  Truth t;
  Frame noisy{};
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    req.seed = seed;
    ASSERT_TRUE(render(req, &noisy, &t, &error));
    for (double h : t.actual.legs_mm) EXPECT_LE(std::fabs(h - 100), 50);
    EXPECT_LE(std::fabs(t.actual.legs_mm[0] - 80), 3.0);
    EXPECT_LE(std::fabs(t.actual.legs_mm[2] - 125), 3.0);
    for (int row = 40; row < 60; ++row) {
      for (int col = 0; col < 88; ++col) {
        if (clean.y[row][col] != 63 || clean.c[row][col] != kCdtDarkGreen) continue;
        const double d = noisy.y[row][col] - 63.0;
        sum += d;
        sum2 += d * d;
        ++carpet;
        // The noise keeps carpet inside its CDT box; a different C byte is a
        // misclassification.
        if (noisy.c[row][col] != kCdtDarkGreen) ++flipped;
      }
    }
  }
  const double sd = std::sqrt(sum2 / carpet - (sum / carpet) * (sum / carpet));
  const double rate = static_cast<double>(flipped) / carpet;
  std::printf("  Y noise sd %.2f (knob 3), CDT errors %.4f (knob 0.002) over %d carpet pixels\n", sd, rate, carpet);
  EXPECT_NEAR(sd, 3.0, 0.3);
  EXPECT_GT(rate, 0.0005);
  EXPECT_LT(rate, 0.006);
}

// The thesis's failure case: someone in dark green behind the wall shows up
// in the C-image as carpet above the wall.
TEST(SyntheticCamera, GreenPersonBehindTheWall) {
  RenderRequest req;
  req.pose = FieldPose{-300, 300, 90};  // facing touch line 1, the person behind it
  req.reading = CameraState{0, 0, 0, {{80, 80, 113}}};
  req.settings = RenderSettings::clean();
  req.scene.clutter = 0;
  int green_above = 0;
  for (bool person : {false, true}) {
    req.scene.green_person = person;
    Frame f{};
    Truth t;
    std::string error;
    ASSERT_TRUE(render(req, &f, &t, &error));
    int count = 0;
    for (int row = 0; row < 10; ++row) {
      for (int col = 0; col < 88; ++col) count += (f.c[row][col] & kCdtDarkGreen) ? 1 : 0;
    }
    if (!person) {
      EXPECT_EQ(count, 0) << "no dark green above the wall without the person";
    }
    green_above = count;
  }
  EXPECT_GT(green_above, 50);
}

TEST(SyntheticCamera, ImpossibleCameraStatesAreRefused) {
  RenderRequest req = line400(80, 0, RenderSettings::clean());  // tilt beyond the joint range
  Frame f{};
  Truth t;
  std::string error;
  EXPECT_FALSE(render(req, &f, &t, &error));
  EXPECT_NE(error.find("joint_out_of_range"), std::string::npos) << error;
  req = line400(-10, 0, RenderSettings::clean());
  req.reading.legs_mm = {{200, 100, 80}};
  EXPECT_FALSE(render(req, &f, &t, &error));
  EXPECT_NE(error.find("impossible_posture"), std::string::npos) << error;
}

}  // namespace
}  // namespace sim
}  // namespace turf
