// The closed loop's head poses (sim/return_task.hpp, return_head_views in
// frames mode) for the active head's cycle counts (bench/head_cycles) and
// benchmarks (bench/bench_head.cpp): pans 0, 30, -30, 60, -60 deg at tilt -10
// looking for walls and painted lines within 4 m, then at tilt 25 looking for
// landmarks 0.3 .. 4 m away; forward1's legs (Table 3.1), the pinhole camera.
#ifndef TURF_BENCH_HEAD_VIEWS_HPP
#define TURF_BENCH_HEAD_VIEWS_HPP

#include "turf/camera.hpp"
#include "turf/head.hpp"

namespace turf {
namespace bench {

constexpr int kLoopHeadViews = 10;  // the first 5 walls/lines, the last 5 landmarks

inline bool loop_head_views(HeadView (&views)[kLoopHeadViews]) {
  CameraModel model{};
  if (make_camera_model(kErs1100Camera, CameraKind::pinhole, &model) != Status::ok) return false;
  constexpr std::int32_t kPans[5] = {0, 30, -30, 60, -60};
  for (int v = 0; v < kLoopHeadViews; ++v) {
    const bool up = v >= 5;
    const HeadLooks looks{!up, !up, up, 4000 * kMmOne, 300 * kMmOne, 4000 * kMmOne};
    const HeadAngles head = head_angles_from_deg_q16((up ? 25 : -10) * kQ16One, kPans[v % 5] * kQ16One, 0);
    if (make_head_view(kErs1100, model, head, kThesisPostures[0].legs, looks, &views[v]) != Status::ok) return false;
  }
  return true;
}

}  // namespace bench
}  // namespace turf

#endif  // TURF_BENCH_HEAD_VIEWS_HPP
