// Faults in the loop (docs/reliability.md): what each fault class does to a
// frame, the joints, the odometry and the truth (sim/faults.hpp), and the
// short forms of the fault runs (`turf simulate faults` is the long one):
// every core call keeps its contract and the filter its invariants under
// every class, and the robot recovers once the fault is over.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "sim/avoidance.hpp"
#include "sim/faults.hpp"
#include "sim/return_task.hpp"
#include "turf/field.hpp"

namespace turf {
namespace {

using sim::Fault;
using sim::FaultClass;

// A frame of known bytes: byte i of the frame holds i mod 251.
std::unique_ptr<Frame> known_frame() {
  auto f = std::make_unique<Frame>();
  std::uint8_t* b = reinterpret_cast<std::uint8_t*>(f.get());
  for (std::size_t i = 0; i < sizeof(Frame); ++i) b[i] = static_cast<std::uint8_t>(i % 251);
  return f;
}

int bytes_changed(const Frame& a, const Frame& b) {
  const std::uint8_t* x = reinterpret_cast<const std::uint8_t*>(&a);
  const std::uint8_t* y = reinterpret_cast<const std::uint8_t*>(&b);
  int n = 0;
  for (std::size_t i = 0; i < sizeof(Frame); ++i) n += x[i] != y[i];
  return n;
}

Fault fault_of(FaultClass c, int first_step = 10, std::uint64_t seed = 7) {
  sim::Random rng{seed};
  return sim::draw_fault(c, first_step, sim::kStandingRobot, &rng);
}

TEST(Faults, EveryClassHasANameAndTheLastingOnesAWindowOfFiveSeconds) {
  for (const auto& n : sim::kFaultClassNames) {
    const Fault f = fault_of(n.value);
    EXPECT_STRNE(sim::fault_name(n.value), "unknown_value");
    const bool one_step = n.value == FaultClass::step_spike || n.value == FaultClass::turn_not_made ||
                          n.value == FaultClass::kidnap;
    EXPECT_EQ(f.end_step - f.first_step, one_step ? 1 : sim::kFaultSteps) << sim::fault_name(n.value);
    EXPECT_EQ(sim::fault_active(f, 9), false);
    EXPECT_EQ(sim::fault_active(f, 10), n.value != FaultClass::none);
    EXPECT_FALSE(sim::fault_active(f, f.end_step));
  }
}

TEST(Faults, FrameFaultsChangeTheFrameAsDescribedAndOnlyInTheirWindow) {
  const auto original = known_frame();
  for (const auto& n : sim::kFaultClassNames) {
    const Fault f = fault_of(n.value);
    auto before = known_frame(), during = known_frame();
    sim::corrupt_frame(f, 9, before.get());
    sim::corrupt_frame(f, 12, during.get());
    EXPECT_EQ(bytes_changed(*before, *original), 0) << sim::fault_name(n.value);
    const int changed = bytes_changed(*during, *original);
    switch (n.value) {
      case FaultClass::bit_flips:  // 211 flips of 21,120 bytes; two may hit one byte
        EXPECT_LE(changed, 211);
        EXPECT_GE(changed, 190);
        break;
      case FaultClass::stuck_row:
        for (int c = 0; c < kImageWidth; ++c) EXPECT_EQ(during->y[f.stuck_index][c], f.stuck_bytes[0]);
        EXPECT_LE(changed, 4 * kImageWidth);
        break;
      case FaultClass::stuck_column:
        for (int r = 0; r < kImageHeight; ++r) EXPECT_EQ(during->c[r][f.stuck_index], f.stuck_bytes[3]);
        EXPECT_LE(changed, 4 * kImageHeight);
        break;
      case FaultClass::empty_c_plane:
        for (int r = 0; r < kImageHeight; ++r) {
          for (int c = 0; c < kImageWidth; ++c) EXPECT_EQ(during->c[r][c], 0);
        }
        EXPECT_EQ(std::memcmp(during->y, original->y, sizeof original->y), 0);
        break;
      case FaultClass::noise_frame:
        EXPECT_GT(changed, static_cast<int>(sizeof(Frame)) * 9 / 10);
        break;
      case FaultClass::mixed:
        break;  // one of the above, or none, a step (below)
      default:
        EXPECT_EQ(changed, 0) << sim::fault_name(n.value);
    }
  }
}

TEST(Faults, AMixedWindowDrawsADifferentFrameFaultFromStepToStepTheSameEachTime) {
  const Fault f = fault_of(FaultClass::mixed);
  int corrupted = 0, dropped = 0;
  for (int step = f.first_step; step < f.end_step; ++step) {
    auto a = known_frame(), b = known_frame();
    sim::corrupt_frame(f, step, a.get());
    sim::corrupt_frame(f, step, b.get());
    EXPECT_EQ(bytes_changed(*a, *b), 0);
    corrupted += bytes_changed(*a, *known_frame()) > 0;
    dropped += sim::frame_dropped(f, step);
  }
  EXPECT_GT(corrupted, 0);
  EXPECT_LT(corrupted + dropped, sim::kFaultSteps);  // "none" is among the draws
}

TEST(Faults, JointsAreOffTheirReadingOnlyByTheClassesBoundsAndInTheWindow) {
  const sim::CameraState reading;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    for (const FaultClass c : {FaultClass::head_off, FaultClass::leg_off, FaultClass::mixed}) {
      const Fault f = fault_of(c, 10, seed);
      const sim::CameraState outside = sim::actual_joints(f, f.end_step, reading);
      const sim::CameraState inside = sim::actual_joints(f, f.first_step, reading);
      EXPECT_EQ(outside.pan_deg, reading.pan_deg);
      EXPECT_EQ(outside.legs_mm, reading.legs_mm);
      const bool head = c != FaultClass::leg_off, legs = c != FaultClass::head_off;
      EXPECT_LE(std::fabs(inside.pan_deg - reading.pan_deg), head ? sim::kHeadOffMaxDeg : 0.0);
      EXPECT_LE(std::fabs(inside.tilt_deg - reading.tilt_deg), head ? sim::kHeadOffMaxDeg : 0.0);
      double legs_off = 0;
      for (int k = 0; k < 3; ++k) legs_off += std::fabs(inside.legs_mm[k] - reading.legs_mm[k]);
      EXPECT_LE(legs_off, legs ? sim::kLegOffMaxMm : 0.0);
      EXPECT_EQ(inside.roll_deg, reading.roll_deg);
    }
  }
}

TEST(Faults, OdometryLiesAtTheSpikeAndTheTurnAlone) {
  const sim::Command walked = sim::forward_step(5);
  const Fault spike = fault_of(FaultClass::step_spike), turn = fault_of(FaultClass::turn_not_made);
  const sim::Command said = sim::odometry_said(spike, spike.first_step, walked);
  EXPECT_DOUBLE_EQ(said.dy_mm, 5 * walked.dy_mm);
  EXPECT_DOUBLE_EQ(said.dtheta_deg, walked.dtheta_deg);
  EXPECT_DOUBLE_EQ(sim::odometry_said(spike, spike.first_step + 1, walked).dy_mm, walked.dy_mm);
  // A step with no translation is said to be five forward steps.
  EXPECT_DOUBLE_EQ(sim::odometry_said(spike, spike.first_step, sim::spot_turn(20)).dy_mm, 5 * sim::kStepLengthMm);
  const sim::Command turned = sim::odometry_said(turn, turn.first_step, walked);
  EXPECT_DOUBLE_EQ(std::fabs(turned.dtheta_deg - walked.dtheta_deg), sim::kTurnNotMadeDeg);
  EXPECT_DOUBLE_EQ(turned.dy_mm, walked.dy_mm);
  const Fault none = fault_of(FaultClass::none);
  EXPECT_DOUBLE_EQ(sim::odometry_said(none, none.first_step, walked).dy_mm, walked.dy_mm);
}

TEST(Faults, AKidnappedRobotIsPutDownInsideTheFieldClearOfTheStandingRobot) {
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const Fault f = fault_of(FaultClass::kidnap, 10, seed);
    const sim::FieldPose& p = f.kidnap_to;
    EXPECT_TRUE(sim::kidnapped_at(f, 10));
    EXPECT_FALSE(sim::kidnapped_at(f, 11));
    EXPECT_LE(std::fabs(p.x_mm), kFieldHalfLengthMm - sim::kKidnapMarginMm);
    EXPECT_LE(std::fabs(p.y_mm), kFieldHalfWidthMm - sim::kKidnapMarginMm);
    EXPECT_LE(std::fabs(p.x_mm) + std::fabs(p.y_mm), kFieldCornerMm - sim::kKidnapMarginMm);
    EXPECT_GE(std::hypot(p.x_mm - sim::kStandingRobot.x_mm, p.y_mm - sim::kStandingRobot.y_mm), sim::kKidnapClearMm);
  }
  EXPECT_FALSE(sim::kidnapped_at(fault_of(FaultClass::none), 10));
}

// ------------------------------------------------------------ in the loop

#if defined(__mips__)
// Under qemu one run of the two hardest classes, and half a minute of
// avoid-lines with mixed faults (about 170 frames).
const FaultClass kLoopClasses[] = {FaultClass::mixed, FaultClass::kidnap};
const FaultClass kAvoidClasses[] = {FaultClass::mixed};
constexpr int kLoopRuns = 1;
constexpr double kAvoidMinutes = 0.5;
#else
const FaultClass kLoopClasses[] = {FaultClass::none,          FaultClass::bit_flips,      FaultClass::stuck_row,
                                   FaultClass::stuck_column,  FaultClass::empty_c_plane,  FaultClass::noise_frame,
                                   FaultClass::head_off,      FaultClass::leg_off,        FaultClass::step_spike,
                                   FaultClass::turn_not_made, FaultClass::frames_dropped, FaultClass::kidnap,
                                   FaultClass::mixed};
const auto& kAvoidClasses = kLoopClasses;
constexpr int kLoopRuns = 2;
constexpr double kAvoidMinutes = 1;
#endif

TEST(FaultsInTheLoop, ReturnKeepsEveryPromiseAndRecoversAfterEveryClass) {
  int recovered = 0, runs = 0;
  std::vector<double> fault_free_e_x;  // class none's runs, when it is among the classes (first)
  for (const FaultClass c : kLoopClasses) {
    bool changed = false;
    sim::ReturnOptions o;
    o.condition = sim::ReturnCondition::both;
    o.observe = sim::ObserveMode::frames;
    o.fault = c;
    for (int run = 0; run < kLoopRuns; ++run) {
      sim::ReturnRun r;
      std::string error;
      ASSERT_TRUE(sim::run_return(o, run, &r, &error)) << sim::fault_name(c) << ": " << error;
      for (const std::string& b : r.first_broken) ADD_FAILURE() << sim::fault_name(c) << ", run " << run << ": " << b;
      EXPECT_EQ(r.broken, 0);
      // The fault began once measuring had, and was over before the walk.
      EXPECT_GE(r.fault_first_step, 0) << sim::fault_name(c);
      EXPECT_TRUE(r.fault_ended) << sim::fault_name(c) << ", run " << run;
      EXPECT_TRUE(r.stopped) << sim::fault_name(c) << ", run " << run;
      recovered += r.recovery_steps >= 0 && r.recovery_steps <= 20;
      ++runs;
      if (c == FaultClass::none) fault_free_e_x.push_back(r.e_x_mm);
      changed = changed || (run < static_cast<int>(fault_free_e_x.size()) && r.e_x_mm != fault_free_e_x[static_cast<std::size_t>(run)]);
      std::printf("  %-14s run %d: e_X %6.0f mm, t_G %5.1f s, fault steps %d-%d, recovered after %d steps\n",
                  sim::fault_name(c), run, r.e_x_mm, r.t_g_s, r.fault_first_step, r.fault_end_step - 1,
                  r.recovery_steps);
    }
    // The fault reached the loop: some run ends elsewhere than without it.
    if (c != FaultClass::none && !fault_free_e_x.empty()) {
      EXPECT_TRUE(changed) << sim::fault_name(c);
    }
  }
  // The long runs recover within 20 steps in 87-100 % by class (docs/reliability.md).
  EXPECT_GE(recovered, runs * 8 / 10) << recovered << " of " << runs;
}

TEST(FaultsInTheLoop, AvoidLinesKeepsEveryPromiseUnderEveryClass) {
  const int steps = static_cast<int>(kAvoidMinutes * 60 / sim::kStepSeconds);
  const int windows = (steps - sim::kFaultPhaseSteps + sim::kFaultPeriodSteps - 1) / sim::kFaultPeriodSteps;
  for (const FaultClass c : kAvoidClasses) {
    sim::AvoidOptions o;
    o.observe = sim::ObserveMode::frames;
    o.minutes = kAvoidMinutes;
    o.fault = c;
    sim::LineAvoidance r;
    std::string error;
    ASSERT_TRUE(sim::run_avoid_lines(o, &r, &error)) << sim::fault_name(c) << ": " << error;
    for (const std::string& b : r.first_broken) ADD_FAILURE() << sim::fault_name(c) << ": " << b;
    EXPECT_EQ(r.broken, 0);
    EXPECT_EQ(r.fault_windows, c == FaultClass::none ? 0 : windows) << sim::fault_name(c);
    EXPECT_GT(r.stops, 0) << sim::fault_name(c);
  }
}

TEST(FaultsInTheLoop, FrameAndJointFaultsNeedFramesMode) {
  sim::ReturnOptions o;
  o.observe = sim::ObserveMode::model;
  o.fault = FaultClass::bit_flips;
  sim::ReturnRun r;
  std::string error;
  EXPECT_FALSE(sim::run_return(o, 0, &r, &error));
  EXPECT_NE(error.find("needs frames mode"), std::string::npos) << error;
  o.fault = FaultClass::kidnap;  // a kidnap is the truth's: model mode takes it
  EXPECT_TRUE(sim::run_return(o, 0, &r, &error)) << error;
}

}  // namespace
}  // namespace turf
