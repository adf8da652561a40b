// The cycle harness's frame-pack modes: the wall/line step and the robot step
// over the frames of build/corpus.pack (usage: bench/cycle_harness.cpp).
#include <cstdio>
#include <cstring>

#include "cycle_harness.hpp"
#include "frame_pack.hpp"
#include "reference/lines.hpp"
#include "turf/camera.hpp"
#include "turf/lines.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace bench {

// The wall/line step over a frame pack (usage: the top of bench/cycle_harness.cpp).
int run_lines(const char* mode, const char* pack_path, std::uint32_t stride) {
  const bool core = std::strcmp(mode, "lines") == 0, points = std::strcmp(mode, "lines_points") == 0;
  const bool table = std::strcmp(mode, "ref_table") == 0, libm = std::strcmp(mode, "ref_libm") == 0;
  if (!core && !points && !table && !libm) return -1;
  static bench::FramePack pack;
  if (!pack.open(pack_path)) return 1;
  static bench::PackedFrame f;
  static LineWorkspace workspace;
  static LineResult result;
  for (std::uint32_t i = 0; i < pack.count(); i += stride) {
    if (!pack.read(i, &f)) {
      std::fprintf(stderr, "cycle_harness: %s: cannot read frame %u\n", pack_path, i);
      return 1;
    }
    const HeadAngles head = f.head();
    if (core || points) {
      CameraModel model{};
      CameraTransform transform{};
      if (make_camera_model(kErs1100Camera, f.kind, &model) != Status::ok ||
          camera_transform(kErs1100, head, f.legs, &transform) != Status::ok) {
        std::fprintf(stderr, "cycle_harness: frame %u: no camera transform\n", i);
        return 1;
      }
      g_sink = static_cast<std::int32_t>(
                   extract_lines(f.frame, transform, model, kDefaultLineParams, &workspace, &result)) +
               result.count;
      if (points) std::printf("%u %d %d %d\n", i, result.edge_points, result.edge_points_dropped, result.count);
    } else {
      ref::Transform transform{};
      if (ref::camera_transform(kErs1100, head, f.legs, &transform) != Status::ok) {
        std::fprintf(stderr, "cycle_harness: frame %u: no camera transform\n", i);
        return 1;
      }
      const ref::LinesD d = ref::extract_lines(f.frame, transform, kErs1100Camera, f.kind, kDefaultLineParams,
                                               table ? ref::Flavour::reference : ref::Flavour::ideal);
      g_sink = static_cast<std::int32_t>(d.points.size() + d.segments.size());
    }
  }
  return 0;
}

// The robot step over a frame pack (usage: the top of bench/cycle_harness.cpp).
// `list` (null: every `stride`-th frame) names a file of frame indices.
int run_robots(const char* mode, const char* pack_path, std::uint32_t stride, const char* list) {
  const bool count = std::strcmp(mode, "robots_count") == 0;
  if (!count && std::strcmp(mode, "robots") != 0) return -1;
  static bench::FramePack pack;
  if (!pack.open(pack_path)) return 1;
  std::FILE* indices = nullptr;
  if (list != nullptr && (indices = std::fopen(list, "r")) == nullptr) {
    std::fprintf(stderr, "cycle_harness: cannot open %s\n", list);
    return 1;
  }
  static bench::PackedFrame f;
  static RobotWorkspace workspace;
  static RobotResult result;
  int status = 0;
  for (std::uint32_t next = 0;; next += stride) {
    std::uint32_t i = next;
    if (indices != nullptr) {
      unsigned long v = 0;
      const int got = std::fscanf(indices, "%lu", &v);
      if (got == EOF) break;
      if (got != 1 || v >= pack.count()) {
        std::fprintf(stderr, "cycle_harness: %s: not a frame index of %s\n", list, pack_path);
        status = 1;
        break;
      }
      i = static_cast<std::uint32_t>(v);
    } else if (i >= pack.count()) {
      break;
    }
    CameraModel model{};
    CameraTransform transform{};
    if (!pack.read(i, &f) || make_camera_model(kErs1100Camera, f.kind, &model) != Status::ok ||
        camera_transform(kErs1100, f.head(), f.legs, &transform) != Status::ok) {
      std::fprintf(stderr, "cycle_harness: %s: frame %u unreadable or without a camera transform\n", pack_path, i);
      status = 1;
      break;
    }
    g_sink = static_cast<std::int32_t>(
                 extract_robots(f.frame, transform, model, kDefaultFootRule, &workspace, &result)) +
             result.count;
    if (count) std::printf("%u %d %d\n", i, result.count, result.tilt == Status::ok ? result.count : 0);
  }
  if (indices != nullptr) std::fclose(indices);
  return status;
}

}  // namespace bench
}  // namespace turf
