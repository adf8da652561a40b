#include "sim/observe.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/view.hpp"
#include "sim/walker.hpp"
#include "turf/field.hpp"
#include "turf/landmarks.hpp"
#include "turf/process_frame.hpp"

namespace turf {
namespace sim {

const EnumName<ObserveMode> kObserveModeNames[2] = {{ObserveMode::model, "model"}, {ObserveMode::frames, "frames"}};

namespace {


double bearing_deg(double xr, double yr) { return std::atan2(-xr, yr) * 180.0 / kPi; }

SeenLine seen_line(LineKind kind, double lambda_mm, double zeta_deg, int feature, const double (&ends)[4]) {
  SeenLine s{};
  s.reading = LineReading{kind, q4_of_mm(std::max(lambda_mm, 0.0)), angle_of_deg(zeta_deg)};
  s.lambda_mm = lambda_mm;
  s.zeta_deg = zeta_deg;
  s.feature = feature;
  std::copy(ends, ends + 4, s.ends_robot);
  return s;
}

}  // namespace

void model_lines(const FieldPose& truth, const CameraState& camera, const Looking& looking, Random* rng,
                 std::vector<SeenLine>* out) {
  View view{};
  if (!looking.lines || !make_view(camera, CameraKind::pinhole, &view)) return;
  std::vector<SeenLine> seen;
  for (int j = 0; j < kFieldLineCount; ++j) {
    const bool wall = kFieldLines[j].kind == FeatureKind::wall;
    if (wall && !looking.walls) continue;
    if (visible_length_mm(view, truth, j) < kMinVisibleMm) continue;
    double lambda = 0, zeta = 0;
    line_from_pose(truth, j, &lambda, &zeta);
    // The reading: eq. 4.3.12-4.3.13's noise at the true distance (sec. 5.4.1).
    const double l = lambda + sigma_lambda_mm(lambda) * rng->normal();
    const double z = zeta + sigma_zeta_deg(lambda) * rng->normal();
    const LineKind kind = !looking.kinds_known ? LineKind::unknown : wall ? LineKind::wall : LineKind::line;
    const FloorSegment s = feature_segment(j);
    double ends[4] = {0, 0, 0, 0};
    field_to_robot(truth, s.x0, s.y0, &ends[0], &ends[1]);
    field_to_robot(truth, s.x1, s.y1, &ends[2], &ends[3]);
    seen.push_back(seen_line(kind, l, z, j, ends));
  }
  // Nearest first (by the true distance: the reading's is noisy).
  std::stable_sort(seen.begin(), seen.end(), [&truth](const SeenLine& a, const SeenLine& b) {
    double la = 0, lb = 0, z = 0;
    line_from_pose(truth, a.feature, &la, &z);
    line_from_pose(truth, b.feature, &lb, &z);
    return la < lb;
  });
  const std::size_t keep = looking.nearest_only ? std::min<std::size_t>(1, seen.size())
                                                : std::min<std::size_t>(kMaxReadings, seen.size());
  out->insert(out->end(), seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(keep));
}

void model_landmarks(const FieldPose& truth, const CameraState& camera, const FilterParams& params, Random* rng,
                     std::vector<LandmarkReading>* out) {
  View view{};
  if (!make_view(camera, CameraKind::pinhole, &view)) return;
  const double bearing_sd = params.landmark_bearing_sd_deg_q16 / 65536.0;
  const double share = params.landmark_distance_sd / 65536.0, floor_mm = params.landmark_distance_sd_min / 16.0;
  for (int k = 0; k < kLandmarkCount && static_cast<int>(out->size()) < kMaxReadings; ++k) {
    double xr = 0, yr = 0;
    field_to_robot(truth, kLandmarks[k].x / 65536.0, kLandmarks[k].y / 65536.0, &xr, &yr);
    const double d = std::hypot(xr, yr);
    if (d > kViewRangeMm || !sees_point(view, xr, yr, kLandmarkBandMm)) continue;
    // The filter's own landmark model (localization.hpp): the reading the thesis's simulator would give.
    const double dist = d + std::max(share * d, floor_mm) * rng->normal();
    const double bearing = bearing_deg(xr, yr) + bearing_sd * rng->normal();
    if (dist <= 0) continue;
    out->push_back(LandmarkReading{k, q4_of_mm(dist), angle_of_deg(bearing)});
  }
}

void model_robots(const FieldPose& truth, const CameraState& camera, const std::vector<OtherRobot>& others, Random* rng,
                  std::vector<SeenRobot>* out) {
  View view{};
  if (!make_view(camera, CameraKind::pinhole, &view)) return;
  for (const OtherRobot& r : others) {
    // Seen when a point of its footprint's outline is in the image: the
    // reading is the nearest such point (the robot step finds the foot it sees).
    double best_x = 0, best_y = 0, best = kRobotViewRangeMm;
    bool seen = false;
    for (int k = 0; k < kFootprintOutlinePoints; ++k) {
      double x = 0, y = 0, xr = 0, yr = 0;
      footprint_outline_point(r.pose, k, &x, &y);
      field_to_robot(truth, x, y, &xr, &yr);
      const double d = std::hypot(xr, yr);
      if (d <= best && sees_point(view, xr, yr, 0.0)) best = d, best_x = xr, best_y = yr, seen = true;
    }
    if (!seen) continue;
    const double range = best * (1.0 + kRobotRangeNoise * rng->normal());
    const double b = (bearing_deg(best_x, best_y) + kRobotBearingNoiseDeg * rng->normal()) * kPi / 180.0;
    out->push_back(SeenRobot{-range * std::sin(b), range * std::cos(b)});
  }
}

// The frames mode's state: the last frame and the core's workspaces.
struct Observer::Core {
  Frame frame;
  bool have_frame = false;
  CameraModel model;
  LineWorkspace lines;
  RobotWorkspace robots;
  ColourWorkspace colours;
  LandmarkResult landmarks;
};

Observer::Observer(ObserveMode mode, const RenderSettings& settings)
    : mode_(mode), settings_(settings), core_(std::make_unique<Core>()) {
  make_camera_model(kErs1100Camera, settings.camera, &core_->model);
}

Observer::~Observer() = default;

const Frame* Observer::last_frame() const { return core_->have_frame ? &core_->frame : nullptr; }

bool Observer::look(const FieldPose& truth, const CameraState& reading, const std::vector<OtherRobot>& others,
                    const Looking& looking, Random* rng, Percept* out, const FrameFault& fault) {
  *out = Percept{};
  View check{};
  if (!make_view(reading, CameraKind::pinhole, &check)) return false;
  if (mode_ == ObserveMode::model) {
    model_lines(truth, reading, looking, rng, &out->lines);
    if (looking.robots) model_robots(truth, reading, others, rng, &out->robots);
    if (looking.landmarks) model_landmarks(truth, reading, kDefaultFilterParams, rng, &out->landmarks);
    return true;
  }
  if (looking.lines || looking.robots || looking.landmarks) {
    RenderRequest request;
    request.pose = truth;
    request.reading = fault.actual != nullptr ? *fault.actual : reading;
    request.scene.robots = others;
    request.settings = settings_;
    request.seed = rng->next();
    Truth t;
    std::string error;
    if (!render(request, &core_->frame, &t, &error)) return false;
    if (fault.corrupt) fault.corrupt(&core_->frame);
    core_->have_frame = true;
    // Every call's arguments are valid: any status but ok breaks its contract.
    const auto expect_ok = [out](Status s, const char* call) {
      if (s != Status::ok) out->broken.push_back(std::string(call) + ": " + status_name(s));
    };
    // The robot knows only its reading: the core's camera from it.
    CameraTransform transform{};
    if (camera_transform(kErs1100, head_angles(reading), leg_heights(reading), &transform) != Status::ok) return false;
    if (looking.lines) {
      LineResult r{};
      expect_ok(extract_lines(core_->frame, transform, core_->model, kDefaultLineParams, &core_->lines, &r),
                "extract_lines");
      for (int k = 0; k < r.count; ++k) {
        LineReading line{};
        const Status read = segment_reading(r, k, &line);  // as process_frame reads it
        if (read != Status::no_segment) expect_ok(read, "segment_reading");
        if (read != Status::ok) continue;
        const LineObservation& o = r.observations[k];
        const double ends[4] = {o.end[0].x / 16.0, o.end[0].y / 16.0, o.end[1].x / 16.0, o.end[1].y / 16.0};
        SeenLine s = seen_line(line.kind, line.lambda / 16.0, angle_to_deg_q16(line.zeta) / 65536.0, -1, ends);
        s.reading = line;  // exactly the core's
        out->lines.push_back(s);
      }
      // One reading a step, the nearest (sec. 6.3; a painted line's two
      // edges would otherwise count twice, and the nearest is the most exact).
      if (looking.nearest_only && out->lines.size() > 1) {
        const auto nearest = std::min_element(out->lines.begin(), out->lines.end(),
                                               [](const SeenLine& a, const SeenLine& b) { return a.lambda_mm < b.lambda_mm; });
        out->lines = std::vector<SeenLine>{*nearest};
      }
    }
    if (looking.robots) {
      RobotResult r{};
      expect_ok(extract_robots(core_->frame, transform, core_->model, kDefaultFootRule, &core_->robots, &r),
                "extract_robots");
      for (int k = 0; k < r.count; ++k) {
        const RobotObservation& o = r.observations[k];
        if (o.status == Status::ok) out->robots.push_back(SeenRobot{o.position.x / 16.0, o.position.y / 16.0});
      }
    }
    if (looking.landmarks) {
      expect_ok(extract_landmarks(core_->frame, transform, core_->model, &core_->colours, &core_->landmarks),
                "extract_landmarks");
      const LandmarkSightings& l = core_->landmarks.sightings;
      for (int k = 0; k < l.count && static_cast<int>(out->landmarks.size()) < kMaxReadings; ++k) {
        if (l.sightings[k].status == Status::ok) out->landmarks.push_back(l.sightings[k].reading);
      }
    }
  }
  return true;
}

}  // namespace sim
}  // namespace turf
