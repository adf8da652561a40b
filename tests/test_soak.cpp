// The soak's short version (docs/reliability.md, "Soak"; the long one is
// `turf simulate soak --minutes 120`): the robot wanders the field in frames
// mode, one process_frame call a step, every call checked (sim/soak_task.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/soak_task.hpp"

namespace turf {
namespace {

#if defined(__mips__)
constexpr double kMinutes = 0.5;  // under qemu: 60 frames (36 s)
#else
constexpr double kMinutes = 5;  // 600 frames
#endif

TEST(Soak, EveryFrameKeepsTheLibrarysPromises) {
  sim::SoakOptions o;
  o.minutes = kMinutes;
  o.window_minutes = kMinutes / 2;
  sim::SoakReport r;
  std::string error;
  ASSERT_TRUE(sim::run_soak(o, &r, &error)) << error;
  std::printf("  %ld frames: %ld faults, %ld line and %ld landmark readings, %ld robots seen, %ld samples re-placed, "
              "%ld wall contacts, %ld collisions\n",
              r.frames, r.faults, r.line_readings, r.landmark_readings, r.robots_seen, r.replaced, r.wall_contacts,
              r.collisions);
  for (const sim::SoakWindow& w : r.windows) {
    std::printf("    %5.1f-%5.1f min: %ld frames, error median %.1f mm (90 %% %.1f, worst %.1f), %.2f deg (90 %% %.2f)\n",
                w.from_min, w.to_min, w.frames, w.median_mm, w.p90_mm, w.worst_mm, w.median_deg, w.p90_deg);
  }
  std::printf("    the estimate outside the field in %ld frames, at most %.1f mm beyond its edge\n", r.estimate_outside,
              r.estimate_outside_worst_mm);
  for (const std::string& f : r.first_faults) ADD_FAILURE() << f;
  EXPECT_EQ(r.faults, 0);
  EXPECT_EQ(r.frames, static_cast<long>(kMinutes * 120));
  EXPECT_EQ(r.statuses["ok"], r.frames);
  EXPECT_GT(r.line_readings, r.frames / 10);
  EXPECT_GT(r.landmark_readings, r.frames / 20);
  // The error's stability is the long run's criterion (its 20-minute windows);
  // a run this short has one window a half, and is only asked to localize.
  ASSERT_EQ(r.windows.size(), 2u);
  for (const sim::SoakWindow& w : r.windows) EXPECT_LT(w.median_mm, 100.0);
}

}  // namespace
}  // namespace turf
