// Google Benchmark: the camera geometry (thesis ch. 3), fixed-point core
// against the double reference, side by side. Target cycles: `make cycles`.
#include <benchmark/benchmark.h>

#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"

namespace {

using namespace turf;

HeadAngles head(std::uint32_t i) {
  return HeadAngles{angle_from_deg(-35 + static_cast<std::int32_t>(i % 11) * 5),
                    angle_from_deg(-60 + static_cast<std::int32_t>(i % 9) * 15), Angle{0}};
}

void BM_camera_transform(benchmark::State& state) {
  std::uint32_t i = 0;
  CameraTransform t{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera_transform(kErs1100, head(i), kThesisPostures[i % 5].legs, &t));
    ++i;
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_camera_transform);

void BM_camera_transform_reference(benchmark::State& state) {
  std::uint32_t i = 0;
  ref::Transform t{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(ref::camera_transform(kErs1100, head(i), kThesisPostures[i % 5].legs, &t));
    ++i;
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_camera_transform_reference);

void BM_ground_point(benchmark::State& state) {
  CameraModel model{};
  (void)make_camera_model(kErs1100Camera, CameraKind::pinhole, &model);
  CameraTransform t{};
  (void)camera_transform(kErs1100, head(3), kThesisPostures[1].legs, &t);
  std::uint32_t i = 0;
  for (auto _ : state) {
    GroundPoint g{};
    const auto x = static_cast<subpx_q8>((i * 37u) % (88u * 256u)), y = static_cast<subpx_q8>(40 * 256 + (i % 19) * 256);
    ++i;
    benchmark::DoNotOptimize(ground_point(t, model, x, y, &g));
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_ground_point);

void BM_ground_point_reference(benchmark::State& state) {
  ref::Transform t{};
  (void)ref::camera_transform(kErs1100, head(3), kThesisPostures[1].legs, &t);
  std::uint32_t i = 0;
  for (auto _ : state) {
    double gx = 0, gy = 0;
    const double x = ((i * 37u) % (88u * 256u)) / 256.0, y = 40.0 + (i % 19);
    ++i;
    benchmark::DoNotOptimize(ref::ground_point(t, kErs1100Camera, CameraKind::pinhole, x, y, &gx, &gy));
    benchmark::DoNotOptimize(gx + gy);
  }
}
BENCHMARK(BM_ground_point_reference);

}  // namespace
