// Faults injected into the closed loop (docs/reliability.md, "Faults in the
// loop"; host only): what goes wrong between the world and the core on a
// real robot, one class at a time or mixed. A fault lasts a window of steps
// (a kidnap or an odometry spike is one step of it) and acts at one of four
// places: the frame after it is rendered (corrupted or not delivered), the
// joints (the frame is taken where the joints really are, the core is given
// what they read), the odometry (the filter is told a step the legs did not
// make) and the truth (the robot is picked up and put down elsewhere).
// Everything a fault draws comes from its own seed, so a run with a fault
// walks the fault-free run's streams until the fault begins.
#ifndef TURF_SIM_FAULTS_HPP
#define TURF_SIM_FAULTS_HPP

#include <cstdint>
#include <vector>

#include "host/camera_state.hpp"
#include "sim/observe.hpp"
#include "sim/random.hpp"
#include "sim/walker.hpp"
#include "sim/world.hpp"
#include "turf/frame.hpp"
#include "turf/names.hpp"

namespace turf {
namespace sim {

using host::CameraState;

enum class FaultClass : std::uint8_t {
  none,
  bit_flips,       // 1 % of the frame's bytes (all four planes) with one bit flipped
  stuck_row,       // one image row holds the same four bytes in every frame of the window
  stuck_column,    // one image column, likewise
  empty_c_plane,   // the colour-detection plane all zero
  noise_frame,     // every byte of the frame uniform at random
  head_off,        // the head's pan and tilt off their readings by up to 10 deg each
  leg_off,         // one leg's height off the posture table's by up to 10 mm
  step_spike,      // one step's odometry 5 times the step walked (5 forward steps if it had no translation)
  turn_not_made,   // one step's odometry says a turn of 45 deg the legs did not make
  frames_dropped,  // no frame for the window (5 s): the filter runs on odometry alone
  kidnap,          // the robot put down at a random pose (one step)
  mixed,           // every step a frame fault, a dropped frame or none; the head and a leg off; both odometry faults
};
constexpr int kFaultClassCount = 13;
extern const EnumName<FaultClass> kFaultClassNames[kFaultClassCount];
inline const char* fault_name(FaultClass f) { return name_in(kFaultClassNames, f); }

// The faults' figures (the issue's): a lasting fault holds for kFaultSteps
// steps (5 s, the frames-dropped figure, used for every lasting class).
constexpr int kFaultSteps = 10;
constexpr double kBitFlipShare = 0.01;
constexpr double kHeadOffMaxDeg = 10.0, kLegOffMaxMm = 10.0;
constexpr double kStepSpikeFactor = 5.0, kTurnNotMadeDeg = 45.0;
// A kidnapped robot is put down with its origin at least this far inside
// the walls (the footprint then is inside) and this far from the standing robot.
constexpr double kKidnapMarginMm = 200.0, kKidnapClearMm = 400.0;

// One run's fault: its class, its window [first_step, end_step), and what it drew.
struct Fault {
  FaultClass kind = FaultClass::none;
  int first_step = -1, end_step = -1;
  std::uint64_t seed = 0;       // the frames' corruption, step by step
  int stuck_index = 0;          // stuck_row: the row, stuck_column: the column
  std::uint8_t stuck_bytes[4] = {0, 0, 0, 0};  // Y, U, V, C
  double pan_off_deg = 0, tilt_off_deg = 0;    // head_off, mixed
  int leg = 0;                                 // leg_off, mixed: which of the three heights
  double leg_off_mm = 0;
  int spike_step = -1, turn_step = -1;         // step_spike, turn_not_made, mixed
  double turn_sign = 1;
  FieldPose kidnap_to{0, 0, 0};                // kidnap: where the robot is put down (at first_step)
};

// A fault of class `kind` beginning at `first_step`; its figures drawn from
// `rng`. Class none: a window with no effect (the fault-free figures of
// the same steps). `avoid`: the standing robot a kidnap stays clear of.
Fault draw_fault(FaultClass kind, int first_step, const FieldPose& avoid, Random* rng);

bool fault_active(const Fault& f, int step);
// The classes that act on the frame or the joints need frames mode.
bool fault_needs_frames(FaultClass kind);

// The frame of `step`, after rendering: corrupted by the fault (unchanged
// when it does not act on frames at that step).
void corrupt_frame(const Fault& f, int step, Frame* frame);
// No frame is delivered at `step`.
bool frame_dropped(const Fault& f, int step);
// The joints as they are at `step`, given their reading.
CameraState actual_joints(const Fault& f, int step, const CameraState& reading);
// What the odometry says was walked at `step` when the legs walked `walked`.
Command odometry_said(const Fault& f, int step, const Command& walked);
// The robot is picked up at the start of `step` (to f.kidnap_to).
bool kidnapped_at(const Fault& f, int step);

// One step's perception through the fault: nothing when the frame is
// dropped, else observer->look with the frame rendered where the joints are
// and corrupted. False as Observer::look.
bool look_through(const Fault& f, int step, Observer* observer, const FieldPose& truth, const CameraState& reading,
                  const std::vector<OtherRobot>& others, const Looking& looking, Random* rng, Percept* out);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_FAULTS_HPP
