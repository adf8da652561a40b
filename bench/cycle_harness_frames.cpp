// The cycle harness's frame-pack modes: the wall/line step, the robot step and
// the landmark step over the frames of build/corpus.pack (usage: bench/cycle_harness.cpp).
#include <cstdio>
#include <cstring>

#include "cycle_harness.hpp"
#include "frame_pack.hpp"
#include "reference/lines.hpp"
#include "turf/camera.hpp"
#include "turf/landmarks.hpp"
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

namespace {

// One frame of a step's mode, with its camera; `count` in the _count mode.
struct StepFrame {
  bool count;
  std::uint32_t index;
  const Frame& frame;
  const CameraModel& model;
  const CameraTransform& transform;
};

// The modes `name` and `name`_count of a step (else -1): calls step(StepFrame)
// for every `stride`-th frame of the pack or (list not null) for the frames
// listed in the file `list`, the camera model and transform made first (a
// frame without them is an error).
template <typename Step>
int over_frames(const char* mode, const char* name, const char* pack_path, std::uint32_t stride, const char* list,
                Step step) {
  const std::size_t length = std::strlen(name);
  const bool count = std::strncmp(mode, name, length) == 0 && std::strcmp(mode + length, "_count") == 0;
  if (!count && std::strcmp(mode, name) != 0) return -1;
  static bench::FramePack pack;
  if (!pack.open(pack_path)) return 1;
  std::FILE* indices = nullptr;
  if (list != nullptr && (indices = std::fopen(list, "r")) == nullptr) {
    std::fprintf(stderr, "cycle_harness: cannot open %s\n", list);
    return 1;
  }
  static bench::PackedFrame f;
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
    step(StepFrame{count, i, f.frame, model, transform});
  }
  if (indices != nullptr) std::fclose(indices);
  return status;
}

}  // namespace

// The robot step over a frame pack (usage: the top of bench/cycle_harness.cpp).
// `list` (null: every `stride`-th frame) names a file of frame indices.
int run_robots(const char* mode, const char* pack_path, std::uint32_t stride, const char* list) {
  static RobotWorkspace workspace;
  static RobotResult result;
  const auto step = [](const StepFrame& f) {
    g_sink = static_cast<std::int32_t>(
                 extract_robots(f.frame, f.transform, f.model, kDefaultFootRule, &workspace, &result)) +
             result.count;
    if (f.count) std::printf("%u %d %d\n", f.index, result.count, result.tilt == Status::ok ? result.count : 0);
  };
  return over_frames(mode, "robots", pack_path, stride, list, step);
}

// The landmark step over a frame pack, as the robot step.
int run_landmarks(const char* mode, const char* pack_path, std::uint32_t stride, const char* list) {
  static ColourWorkspace workspace;
  static LandmarkResult result;
  const auto step = [](const StepFrame& f) {
    const LandmarkSightings& s = result.sightings;
    g_sink = static_cast<std::int32_t>(extract_landmarks(f.frame, f.transform, f.model, &workspace, &result)) + s.count;
    if (!f.count) return;
    int usable = 0;
    for (int k = 0; k < s.count; ++k) usable += s.sightings[k].status == Status::ok ? 1 : 0;
    std::printf("%u %d %d %d %d\n", f.index, s.count, usable, s.tilt == Status::ok ? 1 : 0, result.blobs.count);
  };
  return over_frames(mode, "landmarks", pack_path, stride, list, step);
}

}  // namespace bench
}  // namespace turf
