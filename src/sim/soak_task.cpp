// The soak (soak_task.hpp): a wandering walk through process_frame, checked
// frame by frame.
#include "sim/soak_task.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "host/camera_state.hpp"
#include "sim/filter_checks.hpp"
#include "sim/return_task.hpp"
#include "sim/view.hpp"
#include "target/digest.hpp"
#include "turf/localization.hpp"
#include "turf/names.hpp"

namespace turf {
namespace sim {

namespace {

// The start, the robot standing at the centre and the head's two tilts are
// the return task's (return_task.hpp).
constexpr double kLookAheadMm = 400.0;  // the wander turns away from what is this close ahead

// The behaviour, on the estimate: forward with a wandering turn, and a turn
// on the spot (towards the field's centre) while a wall, or the standing
// robot, is within kLookAheadMm ahead.
Command wander(const Estimate& e, Random* rng, double* heading_bias) {
  const double a = e.theta * M_PI / 180.0;
  const double ax = e.x + kLookAheadMm * std::cos(a), ay = e.y + kLookAheadMm * std::sin(a);
  const bool wall_ahead = std::fabs(ax) > 1400 - 150 || std::fabs(ay) > 900 - 150 || std::fabs(ax) + std::fabs(ay) > 1850;
  // The standing robot within 300 mm of the path ahead (the segment from the estimate to 400 mm ahead).
  const double rx = kStandingRobot.x_mm - e.x, ry = kStandingRobot.y_mm - e.y;
  const double along = std::clamp(rx * std::cos(a) + ry * std::sin(a), 0.0, kLookAheadMm);
  const bool robot_ahead = std::hypot(rx - along * std::cos(a), ry - along * std::sin(a)) < 300;
  if (wall_ahead || robot_ahead) {
    // Turn the way that brings the centre of the field more ahead.
    const double to_centre = std::atan2(-e.y, -e.x) * 180.0 / M_PI;
    return spot_turn(wrap_deg(to_centre - e.theta) >= 0 ? 30.0 : -30.0);
  }
  *heading_bias = std::clamp(*heading_bias + 3.0 * rng->normal(), -10.0, 10.0);
  return forward_step(*heading_bias);
}

// The step's camera state (the head's schedule, the posture's legs) and the
// frame rendered from it at the true pose.
bool render_step(const SoakOptions& o, const FieldPose& truth, const Command& c, long k, Random* rng,
                 CameraState* head, Frame* frame, std::string* error) {
  const double t = static_cast<double>(k) * kStepSeconds;
  head->tilt_deg = head_phase(t) % 2 == 1 ? kLandmarkTiltDeg : kLineTiltDeg;
  head->pan_deg = scheduled_pan_deg(t);
  head->legs_mm = posture_legs_mm(c, static_cast<int>(k));
  RenderRequest request;
  request.pose = truth;
  request.reading = *head;
  request.scene.robots = {OtherRobot{kStandingRobot, Team::blue}};
  request.settings = o.render;
  request.seed = rng->next();
  Truth seen;
  return render(request, frame, &seen, error);
}

void fault(SoakReport* out, long frame, const std::string& what) {
  keep_broken("frame " + std::to_string(frame), what, &out->faults, &out->first_faults);
}

// The library's promises after one process_frame call (filter_checks.hpp).
void check_frame(Status s, const FrameResult& r, const ParticleFilter& f, long frame, SoakReport* out) {
  ++out->statuses[status_name(s)];
  std::vector<std::string> broken;
  if (s != Status::ok && s != Status::domain_error) broken.push_back(std::string("process_frame: ") + status_name(s));
  if (r.camera != Status::ok) broken.push_back(std::string("camera: ") + status_name(r.camera));
  check_filter_state(f, &broken);
  if (s == Status::ok) check_estimate(r.step.estimate, &broken);
  for (const std::string& b : broken) fault(out, frame, b);
  if (s != Status::ok) return;
  const PoseEstimate& e = r.step.estimate;
  if (!inside_field(e.mean.x, e.mean.y)) {
    const double ax = std::fabs(e.mean.x / 16.0), ay = std::fabs(e.mean.y / 16.0);
    const double outside_mm = std::max({ax - 1400, ay - 900, (ax + ay - 2000) / std::sqrt(2.0)});
    ++out->estimate_outside;
    out->estimate_outside_worst_mm = std::max(out->estimate_outside_worst_mm, outside_mm);
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

SoakWindow window_of(double from_min, double to_min, const std::vector<double>& mm, const std::vector<double>& deg) {
  return SoakWindow{from_min,           to_min,           static_cast<long>(mm.size()), quantile(mm, 0.5), quantile(mm, 0.9),
                    quantile(mm, 1.0), quantile(deg, 0.5), quantile(deg, 0.9)};
}

}  // namespace

bool run_soak(const SoakOptions& o, SoakReport* out, std::string* error) {
  *out = SoakReport{};
  Random gait_rng{o.seed * 4 + 1}, sense_rng{o.seed * 4 + 2}, behaviour_rng{o.seed * 4 + 3};
  const Gait gait = draw_gait(o.gait, &gait_rng);
  const auto filter = std::make_unique<ParticleFilter>();
  const auto workspace = std::make_unique<FrameWorkspace>();
  const auto result = std::make_unique<FrameResult>();
  const auto frame = std::make_unique<Frame>();
  FrameSettings settings{};
  FieldPose truth = kReturnStart;
  const Pose start{q4_of_mm(truth.x_mm), q4_of_mm(truth.y_mm), angle_of_deg(truth.theta_deg)};
  if (make_frame_settings(o.render.camera, &settings) != Status::ok ||
      init_gaussian(static_cast<std::uint32_t>(o.seed), kDefaultFilterParams, start, 100 * kMmOne, 10 * kQ16One,
                    filter.get()) != Status::ok) {
    *error = "the filter or the settings refused their set-up";
    return false;
  }
  Estimate e{truth.x_mm, truth.y_mm, truth.theta_deg, 0, 0, 0};
  double heading_bias = 0;
  Command pending = kStand;  // a decision is walked one step late (return_task.cpp)
  Digest digest;
  std::vector<double> err_mm, err_deg;
  const long frames = soak_frames(o.minutes);
  if (frames < 1) {
    *error = "a soak of less than one frame";
    return false;
  }
  const long per_window = std::max(1L, std::lround(o.window_minutes * 60.0 / kStepSeconds));
  for (long k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) * kStepSeconds;
    const Command c = pending;
    pending = wander(e, &behaviour_rng, &heading_bias);
    const Blocked b = walk_unless_blocked(c, o.gait, gait, kStandingRobot, &gait_rng, &truth);
    out->collisions += b == Blocked::by_robot ? 1 : 0;
    out->wall_contacts += b == Blocked::by_wall ? 1 : 0;
    CameraState head;
    if (!render_step(o, truth, c, k, &sense_rng, &head, frame.get(), error)) return false;
    FrameInput input{};
    input.head = host::head_angles(head);
    input.legs = host::leg_heights(head);
    input.odometry = odometry_of(c);
    if (o.record && !o.record(*frame, head, input, error)) return false;
    const Status s = process_frame(*frame, input, settings, filter.get(), workspace.get(), result.get());
    check_frame(s, *result, *filter, k, out);
    out->line_readings += result->readings.line_count;
    out->landmark_readings += result->readings.landmark_count;
    out->robots_seen += result->robots.count;
    out->replaced += result->step.replaced;
    digest.add(s);
    if (s == Status::ok) {
      e = estimate_of(result->step.estimate);
      for (const std::int32_t v : {result->step.estimate.mean.x, result->step.estimate.mean.y,
                                   static_cast<std::int32_t>(result->step.estimate.mean.theta.bam)}) {
        digest.add(v);
      }
    }
    err_mm.push_back(std::hypot(e.x - truth.x_mm, e.y - truth.y_mm));
    err_deg.push_back(std::fabs(wrap_deg(e.theta - truth.theta_deg)));
    ++out->frames;
    if (static_cast<long>(err_mm.size()) == per_window || k + 1 == frames) {
      const double from = static_cast<double>(k + 1 - static_cast<long>(err_mm.size())) * kStepSeconds / 60.0;
      out->windows.push_back(window_of(from, static_cast<double>(k + 1) * kStepSeconds / 60.0, err_mm, err_deg));
      err_mm.clear();
      err_deg.clear();
    }
    if (o.progress) o.progress(k + 1, t + kStepSeconds);
  }
  for (const Particle& p : filter->particles) {
    digest.add(p.pose.x);
    digest.add(p.pose.y);
    digest.add(p.pose.theta.bam);
    digest.add(p.weight);
  }
  out->digest = digest.h;
  const SoakWindow &first = out->windows.front(), &last = out->windows.back();
  out->stable = last.median_mm <= 1.5 * first.median_mm + 5 && last.p90_mm <= 1.5 * first.p90_mm + 10;
  return true;
}

}  // namespace sim
}  // namespace turf
