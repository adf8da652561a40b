// The soak (docs/reliability.md, "Soak"): the robot walks the field for hours
// in frames mode, and every step is one process_frame call, as firmware makes
// it: a frame rendered at the true pose with the camera state as read, the
// step's odometry, the frame's own landmark sightings. Every call is checked
// against what the library promises (its status, the filter's invariants, an
// estimate inside the field) and the localization error is kept by time, so
// that its distribution can be compared from the first to the last window.
// Host only.
#ifndef TURF_SIM_SOAK_TASK_HPP
#define TURF_SIM_SOAK_TASK_HPP

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "host/camera_state.hpp"
#include "sim/render.hpp"
#include "sim/walker.hpp"
#include "turf/frame.hpp"
#include "turf/process_frame.hpp"

namespace turf {
namespace sim {

using host::CameraState;

// Frames a soak of `minutes` walks: one every kStepSeconds.
inline long soak_frames(double minutes) { return static_cast<long>(minutes * 60.0 / kStepSeconds + 0.5); }

struct SoakOptions {
  double minutes = 120;         // simulated time; a step (one frame) every kStepSeconds
  std::uint64_t seed = 1;
  double window_minutes = 20;   // the error's distribution by window
  GaitModel gait;
  RenderSettings render = RenderSettings::thesis_conditions();
  // Called with every frame, the camera state as read and the call's input
  // before the call (to write them for the target program), when set; false
  // stops the run with *error.
  std::function<bool(const Frame&, const CameraState&, const FrameInput&, std::string* error)> record;
  std::function<void(long frame, double t_s)> progress;  // after every frame, when set
};

// The localization error over one window of simulated time.
struct SoakWindow {
  double from_min, to_min;
  long frames;
  double median_mm, p90_mm, worst_mm;  // |estimate - truth| in position
  double median_deg, p90_deg;          // |estimate - truth| in heading
};

struct SoakReport {
  long frames = 0;
  std::map<std::string, long> statuses;  // process_frame's, by name
  // Broken promises: a status outside {ok, domain_error}, a camera state the
  // posture table gives refused, the weights summing to 0, a particle
  // or the estimate beyond kPoseLimit, the generator's state all zero, a
  // negative spread. The first few are described.
  long faults = 0;
  std::vector<std::string> first_faults;
  // The estimate outside the field (inside_field), which the library does not
  // promise (predict may move samples beyond a wall): how often, how far.
  long estimate_outside = 0;
  double estimate_outside_worst_mm = 0;
  long line_readings = 0, landmark_readings = 0, robots_seen = 0, replaced = 0;
  long wall_contacts = 0, collisions = 0;  // the true walk blocked
  std::vector<SoakWindow> windows;
  // The last window's error against the first's: its median within 1.5 times
  // the first's plus 5 mm, its 90th percentile within 1.5 times plus 10 mm.
  bool stable = false;
  std::uint64_t digest = 0;  // every frame's estimate and the final filter (FNV-1a)
};

// False (with *error) when the loop cannot run (a camera state the renderer
// refuses, a filter that refuses its set-up): not a fault of the core.
bool run_soak(const SoakOptions& options, SoakReport* out, std::string* error);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_SOAK_TASK_HPP
