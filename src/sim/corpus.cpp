#include "sim/corpus.hpp"

#include <cmath>
#include <cstdio>

#include "sim/random.hpp"

#include "turf/camera.hpp"

namespace turf {
namespace sim {

using host::Json;

namespace {

// A frame's name from a printf format and its numbers (every name is short).
template <typename... Numbers>
std::string frame_name(const char* format, Numbers... numbers) {
  char name[64];
  std::snprintf(name, sizeof name, format, numbers...);
  return name;
}

CameraState posture(const char* name, double tilt, double pan, double roll) {
  LegHeights legs{};
  (void)find_posture(kThesisPostures, kThesisPostureCount, name, &legs);
  return CameraState{tilt, pan, roll, {{legs.h1 / 16.0, legs.h2 / 16.0, legs.h3 / 16.0}}};
}

struct Builder {
  std::uint64_t seed;
  RenderSettings settings;
  std::vector<CorpusFrame> frames;

  void add(const std::string& name, const std::string& scenario, Json params, const FieldPose& pose,
           const CameraState& reading, SceneSpec scene) {
    RenderRequest r;
    r.pose = pose;
    r.reading = reading;
    r.settings = settings;
    // Every frame its own seed, derived from the corpus seed and its index.
    r.seed = seed * 1000003u + frames.size() + 1;
    scene.clutter_seed = r.seed;
    r.scene = std::move(scene);
    frames.push_back(CorpusFrame{name, scenario, std::move(params), std::move(r)});
  }
};

Json angles(int tilt, int pan) {
  return Json{{"tilt_deg", tilt}, {"pan_deg", pan}};
}

Json with(Json object, const char* key, int value) {
  object[key] = value;
  return object;
}

// Sec. 5.3.1, experiment 1: penalty line 1 (x = -950) at lambda = 400 mm,
// zeta = -30 deg (ahead and to the right), tilt and pan in 5 deg steps.
void add_line400(Builder* b) {
  for (int tilt = -35; tilt <= 15; tilt += 5) {
    for (int pan = -60; pan <= 60; pan += 5) {
      b->add(frame_name("line400_t%+03d_p%+03d", tilt, pan), "line400", angles(tilt, pan), FieldPose{-550, 0, -150},
             posture("forward2", tilt, pan, 0), SceneSpec{});
    }
  }
}

// Experiment 2: facing touch line 1 (zeta = 0) from 100 to 1500 mm, the
// painted lines removed as in the thesis; tilt and pan in 10 deg steps.
void add_touch(Builder* b) {
  for (int d = 100; d <= 1500; d += 100) {
    for (int tilt = -35; tilt <= 15; tilt += 10) {
      for (int pan = -30; pan <= 30; pan += 10) {
        SceneSpec scene;
        scene.painted_lines = false;
        b->add(frame_name("touch_d%04d_t%+03d_p%+03d", d, tilt, pan), "touch",
               with(angles(tilt, pan), "distance_mm", d), FieldPose{-400, 900.0 - d, 90},
               posture("forward2", tilt, pan, 0), scene);
      }
    }
  }
}

// Sec. 5.3.4, Table 5.1: at (-550, 0, 180), penalty line 1 400 mm ahead;
// two robots side by side, a 50 mm gap straight ahead, standing across the
// view (facing +y), d mm before the line (on the observer's side); pan
// -60..60 step 15, tilt -35..15 step 10.
void add_table51(Builder* b) {
  for (int d = -50; d <= 250; d += 50) {
    for (int pan = -60; pan <= 60; pan += 15) {
      for (int tilt = -35; tilt <= 15; tilt += 10) {
        SceneSpec scene;
        if (d >= 0) {
          // Robot frame: x in [-55, 55], y in [-160, 90]; facing +y, its x
          // runs along the field's x and its y along the field's y.
          const double x = -950.0 + d + 55.0;
          scene.robots.push_back(OtherRobot{FieldPose{x, 25.0 + 160.0, 90}, Team::red});
          scene.robots.push_back(OtherRobot{FieldPose{x, -25.0 - 90.0, 90}, Team::blue});
        }
        Json params = angles(tilt, pan);
        params["d_mm"] = d >= 0 ? Json(d) : Json();
        b->add(d >= 0 ? frame_name("table51_d%03d_p%+03d_t%+03d", d, pan, tilt)
                      : frame_name("table51_none_p%+03d_t%+03d", pan, tilt),
               "table51", std::move(params), FieldPose{-550, 0, 180}, posture("forward2", tilt, pan, 0), scene);
      }
    }
  }
}

// Sec. 5.3.2: a robot ahead, facing us, its nearest foot d mm from our
// robot's origin, d = 100..1000; tilt and pan in 10 deg steps.
void add_robot_ahead(Builder* b) {
  for (int d = 100; d <= 1000; d += 100) {
    for (int tilt = -35; tilt <= 15; tilt += 10) {
      for (int pan = -30; pan <= 30; pan += 10) {
        SceneSpec scene;
        scene.robots.push_back(OtherRobot{FieldPose{-800.0 + d + 12.5, 0, 180}, d % 200 ? Team::red : Team::blue});
        b->add(frame_name("robot_d%04d_t%+03d_p%+03d", d, tilt, pan), "robot_ahead",
               with(angles(tilt, pan), "distance_mm", d), FieldPose{-800, 0, 0},
               posture("forward2", tilt, pan, 0), scene);
      }
    }
  }
}

// A uniform point at least `margin` mm inside the field's walls (the corners
// cut at |x| + |y| = 2000), drawn again until it is.
void on_field(Random* rng, double margin, double* x, double* y) {
  do {
    *x = rng->range(-1400 + margin, 1400 - margin);
    *y = rng->range(-900 + margin, 900 - margin);
  } while (std::fabs(*x) + std::fabs(*y) > 2000 - margin * std::sqrt(2.0));
}

// Random game-like scenes.
void add_random(std::uint64_t seed, Builder* b) {
  Random rng{seed ^ 0xA5A5A5A5A5A5A5A5ull};
  for (int i = 0; i < 1000; ++i) {
    FieldPose pose{};
    on_field(&rng, 200, &pose.x_mm, &pose.y_mm);
    pose.theta_deg = rng.range(-180, 180);
    SceneSpec scene;
    const int robots = static_cast<int>(rng.uniform() * 5);
    for (int k = 0; k < robots; ++k) {
      OtherRobot r{};
      do {
        on_field(&rng, 200, &r.pose.x_mm, &r.pose.y_mm);
      } while (std::hypot(r.pose.x_mm - pose.x_mm, r.pose.y_mm - pose.y_mm) < 400);
      r.pose.theta_deg = rng.range(-180, 180);
      r.team = rng.uniform() < 0.5 ? Team::red : Team::blue;
      scene.robots.push_back(r);
    }
    scene.ball = rng.uniform() < 0.5;
    on_field(&rng, 100, &scene.ball_x_mm, &scene.ball_y_mm);
    scene.clutter = static_cast<int>(rng.uniform() * 11);
    scene.green_person = rng.uniform() < 0.15;
    const char* names[kThesisPostureCount] = {"forward1", "forward2", "backward1", "backward2", "turn1"};
    const char* p = names[static_cast<int>(rng.uniform() * kThesisPostureCount) % kThesisPostureCount];
    const double tilt = rng.range(-60, 15), pan = rng.range(-90, 90), roll = rng.range(-10, 10);
    Json params = Json{{"robots", robots}, {"posture", p}};
    b->add(frame_name("random_%04d", i), "random", std::move(params), pose, posture(p, tilt, pan, roll), scene);
  }
}

}  // namespace

std::vector<CorpusFrame> corpus_frames(std::uint64_t seed, const RenderSettings& settings) {
  Builder b{seed, settings, {}};
  add_line400(&b);
  add_touch(&b);
  add_table51(&b);
  add_robot_ahead(&b);
  add_random(seed, &b);
  return b.frames;
}

}  // namespace sim
}  // namespace turf
