// The active head (include/turf/head.hpp, docs/head.md): the views from the
// camera geometry, the choice on clouds whose answer is known, bad input,
// and the choice against the double reference on the SRL benchmark's states
// and the closed loop's clouds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "../bench/head_views.hpp"
#include "../bench/srl_states.hpp"
#include "core/head/head_kernel.hpp"
#include "core/numerics/grid_trig.hpp"
#include "reference/head.hpp"
#include "sim/return_task.hpp"
#include "turf/head.hpp"

namespace turf {
namespace {

std::vector<HeadView> frames_views(sim::ReturnCondition c) {
  return sim::return_head_views(c, sim::ObserveMode::frames, CameraKind::pinhole);
}

double pan_deg(const HeadView& v) { return angle_to_deg_q16(v.head.pan) / 65536.0; }

// A cloud of equal weights: x, y uniform over the given ranges on a grid, theta fixed.
std::unique_ptr<ParticleFilter> grid_cloud(double x0, double x1, double y0, double y1, double theta_deg) {
  auto f = std::make_unique<ParticleFilter>();
  f->params = kDefaultFilterParams;
  for (int i = 0; i < kParticleCount; ++i) {
    const double a = (i % 20) / 19.0, b = (i / 20) / 19.0;
    f->particles[i].pose = Pose{static_cast<mm_q4>(std::lround(16 * (x0 + a * (x1 - x0)))),
                                static_cast<mm_q4>(std::lround(16 * (y0 + b * (y1 - y0)))), angle_from_deg(static_cast<std::int32_t>(theta_deg))};
    f->particles[i].weight = 1u << 20;
  }
  return f;
}

HeadChoice choose(const ParticleFilter& f, const std::vector<HeadView>& views) {
  auto ws = std::make_unique<FilterWorkspace>();
  HeadChoice c{};
  EXPECT_EQ(choose_head(f, views.data(), static_cast<std::int32_t>(views.size()), ws.get(), &c), Status::ok);
  return c;
}

TEST(Head, ViewsMatchTheReferenceGeometry) {
  CameraModel model{};
  ASSERT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &model), Status::ok);
  const LegHeights legs = kThesisPostures[0].legs;
  for (int tilt : {-30, -10, 0, 25}) {
    for (int pan = -60; pan <= 60; pan += 30) {
      const HeadAngles head = head_angles_from_deg_q16(tilt * 65536, pan * 65536, 0);
      const HeadLooks looks{true, true, true, 4000 * kMmOne, 300 * kMmOne, 4000 * kMmOne};
      HeadView v{};
      ASSERT_EQ(make_head_view(kErs1100, model, head, legs, looks, &v), Status::ok) << tilt << " " << pan;
      ref::HeadViewD r{};
      ASSERT_TRUE(ref::make_head_view(kErs1100, kErs1100Camera, CameraKind::pinhole, head, legs, looks, &r));
      const ref::HeadViewD c = ref::from_core(v);
      EXPECT_NEAR(c.bearing_right, r.bearing_right, 1e-3) << tilt << " " << pan;
      EXPECT_NEAR(c.bearing_left, r.bearing_left, 1e-3) << tilt << " " << pan;
      EXPECT_EQ(c.walls, r.walls) << tilt << " " << pan;
      EXPECT_NEAR(c.line_near, r.line_near, 0.2) << tilt << " " << pan;
      EXPECT_NEAR(c.line_far, r.line_far, 0.2) << tilt << " " << pan;
      // At the loop's tilts the edges meet the horizon about the field of
      // view (53 deg) apart, about the pan (the body's pitch and the pan
      // roll the image against the horizon by a few degrees).
      if (tilt == -10 || tilt == 25) {
        EXPECT_NEAR(c.bearing_left - c.bearing_right, 53.0, 7.0) << tilt << " " << pan;
        EXPECT_NEAR((c.bearing_left + c.bearing_right) / 2, pan, 5.0) << tilt << " " << pan;
      }
      // Looking down, the floor is in view from a few cm; looking up 25 deg
      // (the landmark tilt), only far beyond the pillars' reach, if at all.
      if (tilt <= -10) {
        EXPECT_LT(c.line_near, 400.0) << tilt << " " << pan;
      }
      if (tilt == 25) {
        EXPECT_TRUE(!v.walls || c.line_near > 400.0) << c.line_near << " at pan " << pan;
      }
      EXPECT_EQ(v.painted_lines, v.walls);
    }
  }
}

TEST(Head, TheBenchmarksViewsAreTheLoops) {
  // bench/head_views.hpp (no simulator on the target) against sim::return_head_views.
  HeadView bench_views[bench::kLoopHeadViews];
  ASSERT_TRUE(bench::loop_head_views(bench_views));
  const std::vector<HeadView> loop = frames_views(sim::ReturnCondition::both);
  ASSERT_EQ(loop.size(), std::size_t{bench::kLoopHeadViews});
  for (int v = 0; v < bench::kLoopHeadViews; ++v) {
    const HeadView& a = bench_views[v];
    const HeadView& b = loop[static_cast<std::size_t>(v)];
    EXPECT_TRUE(a.head.tilt == b.head.tilt && a.head.pan == b.head.pan && a.bearing_right == b.bearing_right &&
                a.bearing_left == b.bearing_left && a.walls == b.walls && a.painted_lines == b.painted_lines &&
                a.landmarks == b.landmarks && a.line_near == b.line_near && a.line_far == b.line_far &&
                a.landmark_near == b.landmark_near && a.landmark_far == b.landmark_far)
        << "view " << v;
  }
}

TEST(Head, ACloudSpreadAcrossTheFieldLooksAtATouchWall) {
  // Facing goal 2 (+x) at x = 500, y unknown over +-400 mm: the touch walls
  // (left, right) tell y; ahead, penalty line 2 and the goal wall tell x, known.
  const auto f = grid_cloud(490, 510, -400, 400, 0);
  const std::vector<HeadView> views = frames_views(sim::ReturnCondition::lines);
  const HeadChoice c = choose(*f, views);
  EXPECT_EQ(std::fabs(pan_deg(views[static_cast<std::size_t>(c.view)])), 60.0);
  EXPECT_GT(c.score[c.view], c.score[0] + kHeadViewSamples * 256) << "more than a bit a sample above straight ahead";
}

TEST(Head, ACloudSpreadAlongTheFieldLooksAhead) {
  const auto f = grid_cloud(200, 700, -10, 10, 0);
  const std::vector<HeadView> views = frames_views(sim::ReturnCondition::lines);
  const HeadChoice c = choose(*f, views);
  EXPECT_LE(std::fabs(pan_deg(views[static_cast<std::size_t>(c.view)])), 30.0);
  EXPECT_GT(c.score[c.view], 0u);
}

TEST(Head, LandmarksAreLookedForWhereTheyStand) {
  // At the centre facing +x, position unknown over +-300 mm: the pillars at
  // y = +-1100 are to the left and right; ahead there is none within reach.
  const auto f = grid_cloud(-300, 300, -300, 300, 0);
  const std::vector<HeadView> views = frames_views(sim::ReturnCondition::landmarks);
  ASSERT_EQ(views.size(), 5u);
  const HeadChoice c = choose(*f, views);
  EXPECT_EQ(std::fabs(pan_deg(views[static_cast<std::size_t>(c.view)])), 60.0);
  EXPECT_EQ(c.score[0], 0u) << "no pillar ahead within the view";
}

TEST(Head, ATightCloudScoresLittleAndTiesGoToTheFirstView) {
  const auto f = grid_cloud(0, 0, 0, 0, 0);
  std::vector<HeadView> views = frames_views(sim::ReturnCondition::lines);
  const HeadChoice c = choose(*f, views);
  // Every sample the same: no spread, nothing to learn, every score 0.
  for (std::size_t v = 0; v < views.size(); ++v) EXPECT_EQ(c.score[v], 0u);
  EXPECT_EQ(c.view, 0);
}

TEST(Head, BadInputIsRefusedAndChangesNothing) {
  const auto f = grid_cloud(0, 100, 0, 100, 0);
  const std::vector<HeadView> views = frames_views(sim::ReturnCondition::both);
  auto ws = std::make_unique<FilterWorkspace>();
  HeadChoice c{};
  c.view = 77;
  const auto n = static_cast<std::int32_t>(views.size());
  EXPECT_EQ(choose_head(*f, nullptr, n, ws.get(), &c), Status::invalid_argument);
  EXPECT_EQ(choose_head(*f, views.data(), n, nullptr, &c), Status::invalid_argument);
  EXPECT_EQ(choose_head(*f, views.data(), n, ws.get(), nullptr), Status::invalid_argument);
  EXPECT_EQ(choose_head(*f, views.data(), 0, ws.get(), &c), Status::invalid_argument);
  std::vector<HeadView> many(kMaxHeadViews + 1, views[0]);
  EXPECT_EQ(choose_head(*f, many.data(), kMaxHeadViews + 1, ws.get(), &c), Status::invalid_argument);
  HeadView reversed = views[0];
  std::swap(reversed.bearing_left, reversed.bearing_right);
  EXPECT_EQ(choose_head(*f, &reversed, 1, ws.get(), &c), Status::invalid_argument);
  HeadView inverted = views[0];
  inverted.line_near = inverted.line_far + 1;
  EXPECT_EQ(choose_head(*f, &inverted, 1, ws.get(), &c), Status::invalid_argument);
  auto bad_params = std::make_unique<ParticleFilter>(*f);
  bad_params->params.line_zeta_sd_scale = 0;
  EXPECT_EQ(choose_head(*bad_params, views.data(), n, ws.get(), &c), Status::invalid_argument);
  auto zero = std::make_unique<ParticleFilter>(*f);
  for (Particle& p : zero->particles) p.weight = 0;
  EXPECT_EQ(choose_head(*zero, views.data(), n, ws.get(), &c), Status::domain_error);
  EXPECT_EQ(c.view, 77) << "*out untouched on failure";

  CameraModel model{};
  ASSERT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &model), Status::ok);
  HeadView v{};
  const HeadLooks ok{true, true, false, 4000 * kMmOne, 0, 0};
  EXPECT_EQ(make_head_view(kErs1100, model, head_angles_from_deg_q16(0, 120 * 65536, 0), kThesisPostures[0].legs,
                           ok, &v),
            Status::joint_out_of_range);
  HeadLooks reversed_range = ok;
  reversed_range.landmark_near = 10;
  EXPECT_EQ(make_head_view(kErs1100, model, HeadAngles{}, kThesisPostures[0].legs, reversed_range, &v),
            Status::invalid_argument);
  EXPECT_EQ(make_head_view(kErs1100, model, HeadAngles{}, kThesisPostures[0].legs, ok, nullptr),
            Status::invalid_argument);
}

TEST(Head, AnyFilterIsScoredDeterministicallyAndWithinBounds) {
  // Poses anywhere within +-kPoseLimit, any heading, any weights (a sum past
  // 2^32 included), views of any valid shape: ok, the same twice, and each
  // score below its bound (kHeadViewSamples samples, each at most one wall/line
  // and six landmarks, each worth at most 2 x 32 bits).
  Rng rng;
  rng_seed(2512, &rng);
  auto f = std::make_unique<ParticleFilter>();
  f->params = kDefaultFilterParams;
  auto ws = std::make_unique<FilterWorkspace>();
  const auto any = [&rng](std::int32_t lo, std::int32_t hi) {
    return lo + static_cast<std::int32_t>(rng_below(&rng, static_cast<std::uint32_t>(hi - lo + 1)));
  };
  for (int trial = 0; trial < 200; ++trial) {
    const std::int32_t reach = trial % 3 == 0 ? kPoseLimit : trial % 3 == 1 ? 40000 * kMmOne : 1500 * kMmOne;
    for (Particle& p : f->particles) {
      p.pose = Pose{any(-reach, reach), any(-reach, reach), Angle{rng_next(&rng)}};
      p.weight = trial % 4 == 0 ? rng_next(&rng) : rng_next(&rng) >> 12;
    }
    std::vector<HeadView> views(static_cast<std::size_t>(any(1, kMaxHeadViews)));
    for (HeadView& v : views) {
      v.bearing_right = Angle{rng_next(&rng)};
      v.bearing_left = Angle{v.bearing_right.bam + 1u + (rng_next(&rng) >> 1) % 0x7FFFFFFEu};
      v.walls = rng_next(&rng) & 1u, v.painted_lines = rng_next(&rng) & 1u, v.landmarks = rng_next(&rng) & 1u;
      v.line_near = any(0, 8000 * kMmOne), v.line_far = v.line_near + any(0, 8000 * kMmOne);
      v.landmark_near = any(0, 8000 * kMmOne), v.landmark_far = v.landmark_near + any(0, 60000 * kMmOne);
    }
    HeadChoice a{}, b{};
    const auto n = static_cast<std::int32_t>(views.size());
    ASSERT_EQ(choose_head(*f, views.data(), n, ws.get(), &a), Status::ok) << trial;
    ASSERT_EQ(choose_head(*f, views.data(), n, ws.get(), &b), Status::ok) << trial;
    EXPECT_EQ(a.view, b.view);
    EXPECT_EQ(a.view_count, n);
    EXPECT_TRUE(a.view >= 0 && a.view < n);
    for (std::int32_t v = 0; v < n; ++v) {
      EXPECT_EQ(a.score[v], b.score[v]);
      EXPECT_LE(a.score[v], std::uint32_t{kHeadViewSamples} * 7 * 64 * 256) << trial << " view " << v;
      EXPECT_LE(a.score[v], a.score[a.view]);
    }
  }
}

// The core's choice against the reference's scores: the same view, or one the
// reference scores within kTieBits of its best (a sample's feature on the edge
// of a view, seen by one and not the other).
constexpr double kTieBits = 0.5;

struct Agreement {
  int states = 0, same = 0, ties = 0, off = 0;
  double worst_score_error = 0;  // bits, over every view
};

void compare(const ParticleFilter& f, const std::vector<HeadView>& views, Agreement* a) {
  const HeadChoice c = choose(f, views);
  std::vector<ref::PoseD> poses;
  std::vector<std::uint32_t> weights;
  for (const Particle& p : f.particles) poses.push_back(ref::from_core(p.pose)), weights.push_back(p.weight);
  std::vector<ref::HeadViewD> rv;
  for (const HeadView& v : views) rv.push_back(ref::from_core(v));
  const ref::HeadScoresD r = ref::choose_head(poses, weights, f.params, rv);
  ++a->states;
  for (std::size_t v = 0; v < views.size(); ++v) {
    a->worst_score_error = std::max(a->worst_score_error, std::fabs(c.score[v] / 256.0 - r.score[v]));
  }
  const double lost = r.score[static_cast<std::size_t>(r.view)] - r.score[static_cast<std::size_t>(c.view)];
  if (c.view == r.view) {
    ++a->same;
  } else if (lost <= kTieBits) {
    ++a->ties;
  } else {
    ++a->off;
    ADD_FAILURE() << "core view " << c.view << ", reference " << r.view << ": " << lost << " bits lost";
  }
}

TEST(Head, Log2IsWithinItsStatedError) {
  // Every magnitude, both words of the 64-bit value, and 2^k - 2 .. 2^k + 2
  // (where the top bit moves and the low word's bits are shifted in).
  Rng rng;
  rng_seed(77, &rng);
  double worst = 0;
  const auto check = [&worst](std::uint64_t v) {
    const double e = std::fabs(head_kernel::log2_q8(v) - 256 * std::log2(static_cast<double>(v)));
    worst = std::max(worst, e);
  };
  for (int top = 0; top < 64; ++top) {
    for (int d = -2; d <= 2; ++d) {
      const std::uint64_t v = (std::uint64_t{1} << top) + static_cast<std::uint64_t>(d);
      if (v != 0 && v >> top <= 1) check(v);
    }
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t v = (std::uint64_t{rng_next(&rng)} << 32 | rng_next(&rng)) >> (63 - top);
      check(v | 1u);
    }
  }
  EXPECT_EQ(head_kernel::log2_q8(0), 0);
  EXPECT_LE(worst, 0.005 * 256);  // head_kernel.hpp: below 0.005 bit
  EXPECT_GT(worst, 0.0);
}

TEST(Head, TheOctantPrefilterKeepsEveryLandmarkTheRaysTake) {
  // choose_head tests a landmark against the edges' rays only when its octant
  // is among the wedge's (widened by 0.35 deg): that must never drop one the
  // rays take (near and far, on the axes, wedges from 2^-32 turn to 180 deg),
  // and it should drop most of those a narrow wedge does not hold.
  Rng rng;
  rng_seed(4096, &rng);
  const auto any = [&rng](std::int32_t r) { return static_cast<std::int32_t>(rng_below(&rng, 2u * r + 1)) - r; };
  int taken = 0, kept = 0, outside = 0, outside_dropped = 0;
  for (int t = 0; t < 200000; ++t) {
    const Angle theta{t % 4 == 0 ? (rng_next(&rng) >> 29) << 29 : rng_next(&rng)};
    const std::uint32_t widths[5] = {1u, 1u << 21, (1u << 22) + rng_below(&rng, 4096), 0x7FFFFFFFu,
                                     0x08000000u + (rng_next(&rng) >> 3)};
    const Angle right{t % 3 == 0 ? (rng_next(&rng) >> 29) << 29 : rng_next(&rng)};
    const Angle left{right.bam + widths[t % 5]};
    const std::int32_t r = t % 3 == 0 ? 3 : t % 3 == 1 ? 200 : 34000;
    const std::int32_t x = t % 7 == 0 ? 0 : any(r), y = t % 11 == 0 ? 0 : any(r);
    const grid_trig::SinCosQ12 a = grid_trig::sincos(theta + right), b = grid_trig::sincos(theta + left);
    const bool rays = a.cos * y - a.sin * x >= 0 && b.cos * y - b.sin * x <= 0;
    const bool octants = (head_kernel::octant_bit(x, y) & head_kernel::octants_near(theta + right, theta + left)) != 0;
    taken += rays ? 1 : 0;
    kept += rays && octants ? 1 : 0;
    const bool narrow = widths[t % 5] >= (1u << 22) && widths[t % 5] < (1u << 29);  // 0.35 .. 45 deg
    if (!rays && narrow && (x != 0 || y != 0)) ++outside, outside_dropped += octants ? 0 : 1;
  }
  EXPECT_GT(taken, 20000);
  EXPECT_EQ(kept, taken);
  EXPECT_GT(outside_dropped, outside / 2);
}

TEST(HeadDifferential, TheChoiceOnTheSrlStatesIsTheReferences) {
  auto ws = std::make_unique<FilterWorkspace>();
  Agreement a;
  for (int k = 0; k < bench::kSrlStateCount; ++k) {
    auto s = std::make_unique<bench::SrlState>();
    ASSERT_TRUE(bench::srl_build_state(k, s.get(), ws.get()));
    for (sim::ReturnCondition c : {sim::ReturnCondition::lines, sim::ReturnCondition::landmarks,
                                   sim::ReturnCondition::both}) {
      compare(s->filter, frames_views(c), &a);
    }
  }
  EXPECT_EQ(a.off, 0);
  EXPECT_GE(a.same, a.states * 9 / 10);
  EXPECT_LT(a.worst_score_error, 2.0);
  std::printf("SRL states: %d, the same view %d, ties %d; worst score difference %.3f bits\n", a.states, a.same,
              a.ties, a.worst_score_error);
}

TEST(HeadDifferential, TheChoiceOnTheLoopsCloudsIsTheReferences) {
  // The clouds of five traced `return` runs (both, model, active head),
  // every fifth step, weights equal (the trace keeps the poses).
  sim::ReturnOptions o;
  o.condition = sim::ReturnCondition::both;
  o.head = sim::HeadMode::active;
  o.trace = true;
  Agreement a;
  const std::vector<HeadView> views = frames_views(sim::ReturnCondition::both);
  for (int run = 0; run < 5; ++run) {
    sim::ReturnRun r;
    std::string error;
    ASSERT_TRUE(sim::run_return(o, run, &r, &error)) << error;
    for (std::size_t k = 0; k < r.trace.size(); k += 5) {
      auto f = std::make_unique<ParticleFilter>();
      f->params = o.filter;
      for (int i = 0; i < kParticleCount; ++i) {
        const sim::FieldPose& p = r.trace[k].particles[static_cast<std::size_t>(i)];
        f->particles[i] = Particle{Pose{static_cast<mm_q4>(std::lround(p.x_mm * 16)),
                                        static_cast<mm_q4>(std::lround(p.y_mm * 16)),
                                        angle_from_deg_q16(static_cast<std::int32_t>(std::lround(p.theta_deg * 65536)))},
                                   1u << 22};
      }
      compare(*f, views, &a);
    }
  }
  EXPECT_GE(a.states, 60);
  EXPECT_EQ(a.off, 0);
  EXPECT_GE(a.same, a.states * 9 / 10);
  EXPECT_LT(a.worst_score_error, 2.0);
  std::printf("loop clouds: %d, the same view %d, ties %d; worst score difference %.3f bits\n", a.states, a.same,
              a.ties, a.worst_score_error);
}

}  // namespace
}  // namespace turf
