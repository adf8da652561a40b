// docs/embedding.md's example: one call a frame, everything static.
// Built outside the tree against an installed turf (tests/install/run):
//   c++ example.cpp $(pkg-config --cflags --libs turf)   ./a.out FRAME.pam
#include <cstdio>
#include <turf/process_frame.hpp>

static turf::FrameSettings settings;    // read only after start-up
static turf::ParticleFilter filter;     // the state carried from frame to frame
static turf::FrameWorkspace workspace;  // scratch, kFrameWorkspaceBytes
static turf::FrameResult result;
static turf::Frame frame;               // the camera's buffer
static std::uint8_t file[turf::kFramePamSize];

int main(int argc, char** argv) {
  using namespace turf;
  std::FILE* f = argc == 2 ? std::fopen(argv[1], "rb") : nullptr;
  const std::size_t n = f != nullptr ? std::fread(file, 1, sizeof file, f) : 0;
  if (f != nullptr) std::fclose(f);
  FrameParseError error{};
  if (parse_frame_pam(file, static_cast<std::uint32_t>(n), &frame, &error) != Status::ok) return 1;
  LegHeights legs{};
  if (make_frame_settings(CameraKind::pinhole, &settings) != Status::ok ||
      find_posture(kThesisPostures, kThesisPostureCount, "forward2", &legs) != Status::ok ||
      init_gaussian(1, kDefaultFilterParams, Pose{-550 * kMmOne, 0, angle_from_deg(180)}, 100 * kMmOne,
                    10 * kQ16One, &filter) != Status::ok) {
    return 1;
  }
  FrameInput input{};
  input.head = HeadAngles{angle_from_deg(-15), angle_from_deg(0), angle_from_deg(0)};
  input.legs = legs;
  input.odometry = Odometry{0, 0, angle_from_deg(0)};  // standing still
  const Status s = process_frame(frame, input, settings, &filter, &workspace, &result);
  std::printf("%s: %d wall/line readings, %d robots, x %d y %d (mm/16)\n", status_name(s),
              static_cast<int>(result.readings.line_count), static_cast<int>(result.robots.count),
              static_cast<int>(result.step.estimate.mean.x), static_cast<int>(result.step.estimate.mean.y));
  return s == Status::ok ? 0 : 1;
}
