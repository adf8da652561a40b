#include "sim/faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "turf/field.hpp"

namespace turf {
namespace sim {

const EnumName<FaultClass> kFaultClassNames[kFaultClassCount] = {
    {FaultClass::none, "none"},
    {FaultClass::bit_flips, "bit-flips"},
    {FaultClass::stuck_row, "stuck-row"},
    {FaultClass::stuck_column, "stuck-column"},
    {FaultClass::empty_c_plane, "empty-c-plane"},
    {FaultClass::noise_frame, "noise-frame"},
    {FaultClass::head_off, "head-off"},
    {FaultClass::leg_off, "leg-off"},
    {FaultClass::step_spike, "step-spike"},
    {FaultClass::turn_not_made, "turn-not-made"},
    {FaultClass::frames_dropped, "frames-dropped"},
    {FaultClass::kidnap, "kidnap"},
    {FaultClass::mixed, "mixed"},
};

namespace {

constexpr int kFrameBytes = static_cast<int>(sizeof(Frame));

// The one-step classes act at first_step alone.
bool one_step(FaultClass k) {
  return k == FaultClass::step_spike || k == FaultClass::turn_not_made || k == FaultClass::kidnap;
}

// The frame fault of `step`: the class's own, or in a mixed window one of
// the frame faults, a dropped frame or none, drawn for the step.
FaultClass frame_fault(const Fault& f, int step) {
  if (!fault_active(f, step)) return FaultClass::none;
  if (f.kind != FaultClass::mixed) return f.kind;
  static constexpr FaultClass kMixedFrames[7] = {FaultClass::none,          FaultClass::bit_flips,
                                                 FaultClass::stuck_row,     FaultClass::stuck_column,
                                                 FaultClass::empty_c_plane, FaultClass::noise_frame,
                                                 FaultClass::frames_dropped};
  Random r{f.seed ^ (0xA24BAED4963EE407ull * static_cast<std::uint64_t>(step + 1))};
  return kMixedFrames[r.integer(0, 6)];
}

// A pose whose origin is kKidnapMarginMm inside the walls (the corners'
// sloped walls too) and kKidnapClearMm from `avoid`, heading anywhere.
FieldPose kidnap_pose(const FieldPose& avoid, Random* rng) {
  const double hx = kFieldHalfLengthMm - kKidnapMarginMm, hy = kFieldHalfWidthMm - kKidnapMarginMm;
  for (;;) {
    const FieldPose p{rng->range(-hx, hx), rng->range(-hy, hy), rng->range(-180.0, 180.0)};
    const bool in_corner = std::fabs(p.x_mm) + std::fabs(p.y_mm) > kFieldCornerMm - kKidnapMarginMm * std::sqrt(2.0);
    if (!in_corner && std::hypot(p.x_mm - avoid.x_mm, p.y_mm - avoid.y_mm) >= kKidnapClearMm) return p;
  }
}

}  // namespace

Fault draw_fault(FaultClass kind, int first_step, const FieldPose& avoid, Random* rng) {
  Fault f;
  f.kind = kind;
  f.first_step = first_step;
  f.end_step = first_step + (one_step(kind) ? 1 : kFaultSteps);
  f.seed = rng->next();
  const bool row = kind == FaultClass::stuck_row;
  f.stuck_index = static_cast<int>(rng->integer(0, (row ? kImageHeight : kImageWidth) - 1));
  for (std::uint8_t& b : f.stuck_bytes) b = static_cast<std::uint8_t>(rng->integer(0, 255));
  f.pan_off_deg = rng->range(-kHeadOffMaxDeg, kHeadOffMaxDeg);
  f.tilt_off_deg = rng->range(-kHeadOffMaxDeg, kHeadOffMaxDeg);
  f.leg = static_cast<int>(rng->integer(0, 2));
  f.leg_off_mm = rng->range(-kLegOffMaxMm, kLegOffMaxMm);
  f.turn_sign = rng->uniform() < 0.5 ? -1.0 : 1.0;
  if (kind == FaultClass::step_spike) f.spike_step = first_step;
  if (kind == FaultClass::turn_not_made) f.turn_step = first_step;
  if (kind == FaultClass::mixed) {
    f.spike_step = first_step + static_cast<int>(rng->integer(0, kFaultSteps - 1));
    f.turn_step = first_step + static_cast<int>(rng->integer(0, kFaultSteps - 1));
  }
  f.kidnap_to = kidnap_pose(avoid, rng);
  return f;
}

bool fault_active(const Fault& f, int step) {
  return f.kind != FaultClass::none && step >= f.first_step && step < f.end_step;
}

bool fault_needs_frames(FaultClass k) {
  return k == FaultClass::bit_flips || k == FaultClass::stuck_row || k == FaultClass::stuck_column ||
         k == FaultClass::empty_c_plane || k == FaultClass::noise_frame || k == FaultClass::head_off ||
         k == FaultClass::leg_off || k == FaultClass::mixed;
}

void corrupt_frame(const Fault& f, int step, Frame* frame) {
  const FaultClass k = frame_fault(f, step);
  Random r{f.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(step + 1)};
  std::uint8_t* bytes = reinterpret_cast<std::uint8_t*>(frame);
  std::uint8_t(*planes[4])[kImageWidth] = {frame->y, frame->u, frame->v, frame->c};
  switch (k) {
    case FaultClass::bit_flips:
      for (int n = 0; n < static_cast<int>(kBitFlipShare * kFrameBytes + 0.5); ++n) {
        bytes[r.integer(0, kFrameBytes - 1)] ^= static_cast<std::uint8_t>(1u << r.integer(0, 7));
      }
      break;
    case FaultClass::stuck_row:
      for (int p = 0; p < 4; ++p) std::memset(planes[p][f.stuck_index % kImageHeight], f.stuck_bytes[p], kImageWidth);
      break;
    case FaultClass::stuck_column:
      for (int p = 0; p < 4; ++p) {
        for (int row = 0; row < kImageHeight; ++row) planes[p][row][f.stuck_index % kImageWidth] = f.stuck_bytes[p];
      }
      break;
    case FaultClass::empty_c_plane:
      std::memset(frame->c, 0, sizeof frame->c);
      break;
    case FaultClass::noise_frame:
      for (int i = 0; i < kFrameBytes; ++i) bytes[i] = static_cast<std::uint8_t>(r.next() >> 56);
      break;
    default:
      break;
  }
}

bool frame_dropped(const Fault& f, int step) { return frame_fault(f, step) == FaultClass::frames_dropped; }

CameraState actual_joints(const Fault& f, int step, const CameraState& reading) {
  CameraState actual = reading;
  if (!fault_active(f, step)) return actual;
  if (f.kind == FaultClass::head_off || f.kind == FaultClass::mixed) {
    actual.pan_deg += f.pan_off_deg;
    actual.tilt_deg += f.tilt_off_deg;
  }
  if (f.kind == FaultClass::leg_off || f.kind == FaultClass::mixed) actual.legs_mm[f.leg] += f.leg_off_mm;
  return actual;
}

Command odometry_said(const Fault& f, int step, const Command& walked) {
  Command said = walked;
  if (step == f.spike_step) {
    // A step with no translation (standing, turning on the spot) is said to
    // be that many forward steps.
    if (said.dx_mm == 0 && said.dy_mm == 0) said.dy_mm = kStepLengthMm;
    said.dx_mm *= kStepSpikeFactor, said.dy_mm *= kStepSpikeFactor;
  }
  if (step == f.turn_step) said.dtheta_deg += f.turn_sign * kTurnNotMadeDeg;
  return said;
}

bool kidnapped_at(const Fault& f, int step) { return f.kind == FaultClass::kidnap && step == f.first_step; }

bool look_through(const Fault& f, int step, Observer* observer, const FieldPose& truth, const CameraState& reading,
                  const std::vector<OtherRobot>& others, const Looking& looking, Random* rng, Percept* out) {
  if (frame_dropped(f, step)) {
    *out = Percept{};
    return true;
  }
  const CameraState actual = actual_joints(f, step, reading);
  FrameFault tamper;
  tamper.actual = &actual;
  if (fault_active(f, step)) tamper.corrupt = [&f, step](Frame* frame) { corrupt_frame(f, step, frame); };
  return observer->look(truth, reading, others, looking, rng, out, tamper);
}

}  // namespace sim
}  // namespace turf
