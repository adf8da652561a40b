#include "eval/landmarks_experiment.hpp"

#include <cmath>

#include "eval/corpus_index.hpp"
#include "eval/frame_reports.hpp"
#include "sim/render.hpp"
#include "sim/world.hpp"

namespace turf {
namespace eval {

const EnumName<ref::LandmarkDistanceRule> kLandmarkRuleNames[kLandmarkRules] = {
    {ref::LandmarkDistanceRule::height, "height"},
    {ref::LandmarkDistanceRule::boundary, "boundary"},
    {ref::LandmarkDistanceRule::width, "width"},
    {ref::LandmarkDistanceRule::centres, "centres"}};

double bearing_difference_deg(double a, double b) {
  const double d = std::fmod(a - b, 360.0);
  if (d > 180) return d - 360;
  return d <= -180 ? d + 360 : d;
}

bool pillar_in_view(const sim::Camera& camera, double x_mm, double y_mm) {
  constexpr int kPoints = 64;
  for (const double z : {sim::kLandmarkPoleTop, sim::kLandmarkTop}) {
    for (int i = 0; i < kPoints; ++i) {
      const double a = 2 * sim::kPi * i / kPoints;
      const sim::Vec3 p{x_mm + sim::kLandmarkRadius * std::cos(a), y_mm + sim::kLandmarkRadius * std::sin(a), z};
      double px = 0, py = 0;
      if (camera.project(p, &px, &py) != Status::ok) return false;
      if (px < -0.5 || px > kImageWidth - 0.5 || py < -0.5 || py > kImageHeight - 0.5) return false;
    }
  }
  return true;
}

bool LandmarkFrame::any_in_image() const {
  for (const PillarTruth& p : pillars) {
    if (p.in_image) return true;
  }
  return false;
}

const LandmarkSeen* LandmarkFrame::matched(int k) const {
  for (const LandmarkSeen& s : seen) {
    if (s.pillar == k) return &s;
  }
  return nullptr;
}

namespace {

// The index of a landmark's name in kLandmarks, or -1.
int landmark_named(const std::string& name) {
  for (int k = 0; k < kLandmarkCount; ++k) {
    if (name == kLandmarks[k].name) return k;
  }
  return -1;
}

bool read_listed(const Json& listed, const std::string& what, LandmarkFrame* out, Failure* f) {
  for (const Json& l : listed) {
    const Json* name = host::member(l, "name");
    const int k = name != nullptr && name->is_string() ? landmark_named(name->get<std::string>()) : -1;
    if (k < 0) return fail(f, "bad_side_file", what + ": truth.landmarks names no pillar of kLandmarks");
    out->pillars[k].in_image = true;
  }
  return true;
}

}  // namespace

bool read_landmark_truth(const Json& side, CameraKind kind, const std::string& what, LandmarkFrame* out,
                         Failure* f) {
  const Json* truth = host::member(side, "truth");
  const Json* pose = truth != nullptr ? host::member(*truth, "pose") : nullptr;
  const Json* listed = truth != nullptr ? host::member(*truth, "landmarks") : nullptr;
  sim::FieldPose p{0, 0, 0};
  if (pose == nullptr || !host::number_member(*pose, "x_mm", &p.x_mm) ||
      !host::number_member(*pose, "y_mm", &p.y_mm) || !host::number_member(*pose, "theta_deg", &p.theta_deg) ||
      listed == nullptr || !listed->is_array()) {
    return fail(f, "bad_side_file", what + ": side file without truth.pose or truth.landmarks");
  }
  CameraState actual;
  if (!truth_camera(side, what, &actual, f)) return false;
  sim::Camera camera;
  if (sim::make_camera(sim::core_resolution(actual), kind, &camera) != Status::ok) {
    return fail(f, "bad_side_file", what + ": truth.camera is no state of the camera");
  }
  for (int k = 0; k < kLandmarkCount; ++k) {
    PillarTruth& t = out->pillars[k];
    sim::field_to_robot(p, kLandmarks[k].x / 65536.0, kLandmarks[k].y / 65536.0, &t.x_mm, &t.y_mm);
    t.distance_mm = std::hypot(t.x_mm, t.y_mm);
    t.bearing_deg = std::atan2(-t.x_mm, t.y_mm) * 180 / sim::kPi;
    t.in_image = false;
    t.in_view = pillar_in_view(camera, t.x_mm, t.y_mm);
  }
  return read_listed(*listed, what, out, f);
}

void add_sightings(const LandmarksReport& report, LandmarkFrame* out) {
  out->tilt = report.tilt;
  for (const LandmarkReport& l : report.landmarks) {
    LandmarkSeen s;
    s.landmark = l.landmark;
    s.status = l.status;
    s.distance_mm = l.distance_mm;
    s.bearing_deg = l.bearing_deg;
    s.centre[0] = l.centre[0];
    s.centre[1] = l.centre[1];
    out->seen.push_back(s);
  }
}

namespace {

// The pair (usable sighting, pillar in view) nearest in bearing, neither
// matched yet, within kLandmarkPlaceDeg (naming the pillar when `named`);
// false when there is none.
bool nearest_pair(const LandmarkFrame& frame, const bool taken[kLandmarkCount], bool named, int* seen, int* pillar) {
  double best = kLandmarkPlaceDeg;
  bool any = false;
  for (std::size_t i = 0; i < frame.seen.size(); ++i) {
    const LandmarkSeen& s = frame.seen[i];
    if (!s.usable() || s.pillar >= 0) continue;
    for (int k = 0; k < kLandmarkCount; ++k) {
      const PillarTruth& p = frame.pillars[k];
      if (!p.in_view || taken[k] || (named && s.landmark != k)) continue;
      const double miss = std::fabs(bearing_difference_deg(s.bearing_deg, p.bearing_deg));
      if (miss > best || (any && miss == best)) continue;
      best = miss;
      any = true;
      *seen = static_cast<int>(i);
      *pillar = k;
    }
  }
  return any;
}

}  // namespace

void match_landmarks(LandmarkFrame* frame) {
  bool taken[kLandmarkCount] = {};
  for (const bool named : {true, false}) {
    int i = 0, k = 0;
    while (nearest_pair(*frame, taken, named, &i, &k)) {
      frame->seen[static_cast<std::size_t>(i)].pillar = k;
      taken[k] = true;
    }
  }
  for (LandmarkSeen& s : frame->seen) {
    const bool named = s.usable() && s.landmark >= 0 && s.landmark < kLandmarkCount;
    s.named_right = named && frame->pillars[s.landmark].in_image &&
                    std::fabs(bearing_difference_deg(s.bearing_deg, frame->pillars[s.landmark].bearing_deg)) <=
                        kLandmarkPlaceDeg;
  }
}

void add_rule_distances(const FrameWithCamera& input, LandmarkFrame* frame) {
  bool any = false;
  for (const LandmarkSeen& s : frame->seen) any = any || s.pillar >= 0;
  if (!any) return;
  for (int r = 0; r < kLandmarkRules; ++r) {
    const ref::LandmarksD d = ref::extract_landmarks(input.frame, input.ref_transform, kErs1100Camera, input.kind,
                                                     kLandmarkRuleNames[r].value);
    for (LandmarkSeen& s : frame->seen) {
      if (s.pillar < 0) continue;
      double best = 2;
      for (const ref::SightingD& g : d.sightings.sightings) {
        const double miss = std::hypot(g.centre_x - s.centre[0], g.centre_y - s.centre[1]);
        if (g.landmark != s.landmark || miss > best) continue;
        best = miss;
        s.rule_mm[r] = g.status == Status::ok ? g.distance_mm : kNaN;
      }
    }
  }
}

namespace {

// Why pillar k (in view) was not found: an unusable sighting's status naming
// it, the image tilt's when no pair was made, else not_seen.
std::string missed_reason(const LandmarkFrame& frame, int k) {
  for (const LandmarkSeen& s : frame.seen) {
    if (!s.usable() && s.landmark == k) return status_name(s.status);
  }
  return frame.tilt != Status::ok ? status_name(frame.tilt) : "not_seen";
}

}  // namespace

void add_pillar(const LandmarkFrame& frame, int k, LandmarksSummary* s) {
  const PillarTruth& p = frame.pillars[k];
  if (!p.in_view) return;
  ++s->in_view;
  const LandmarkSeen* m = frame.matched(k);
  if (m == nullptr) {
    ++s->missed[missed_reason(frame, k)];
    return;
  }
  ++s->found;
  s->right += m->landmark == k ? 1 : 0;
  const double e = (m->distance_mm - p.distance_mm) / p.distance_mm;
  s->bearing_abs_deg.add(std::fabs(bearing_difference_deg(m->bearing_deg, p.bearing_deg)));
  s->error.add(e);
  s->error_abs.add(std::fabs(e));
  s->within += std::fabs(e) <= kLandmarkWithin ? 1 : 0;
  bool all_rules = true;
  for (const double d : m->rule_mm) all_rules = all_rules && std::isfinite(d);
  if (!all_rules) return;
  ++s->rules_compared;
  for (int r = 0; r < kLandmarkRules; ++r) {
    const double error = (m->rule_mm[r] - p.distance_mm) / p.distance_mm;
    s->rule_abs[r].add(std::fabs(error));
    s->rule_error[r].add(error);
  }
}

void add_frame(const LandmarkFrame& frame, LandmarkReadings* r) {
  ++r->frames;
  r->tilt_not_ok += frame.tilt != Status::ok ? 1 : 0;
  int usable = 0;
  for (const LandmarkSeen& s : frame.seen) {
    ++r->sightings;
    if (!s.usable()) {
      ++r->unusable[status_name(s.status)];
      continue;
    }
    ++usable;
    r->at_pillar_in_view += s.pillar >= 0 ? 1 : 0;
    r->not_in_view += s.pillar >= 0 ? 0 : 1;
    r->false_readings += s.named_right ? 0 : 1;
  }
  r->usable += usable;
  if (frame.any_in_image()) return;
  ++r->frames_without_pillars;
  r->frames_without_pillars_reporting += usable > 0 ? 1 : 0;
}

int landmark_band(double distance_mm) {
  int band = 0;
  while (band + 1 < kLandmarkBands && distance_mm >= kLandmarkBandFromMm[band + 1]) ++band;
  return band;
}

void summarize(LandmarksExperiment* e) {
  for (const LandmarkFrame& frame : e->frames) {
    add_frame(frame, &e->readings);
    for (int k = 0; k < kLandmarkCount; ++k) {
      const double d = frame.pillars[k].distance_mm;
      add_pillar(frame, k, &e->bands[landmark_band(d)]);
      add_pillar(frame, k, &e->all);
      if (d >= kLandmarkGoalFromMm && d < kLandmarkGoalToMm) add_pillar(frame, k, &e->goal_range);
    }
  }
}

bool run_landmarks_experiment(const LandmarksExperimentOptions& options, LandmarksExperiment* out, Failure* f) {
  out->options = options;
  const auto view = [&](const CorpusFrame& frame, Failure* failure) {
    LandmarksReport report;
    if (!report_landmarks(frame.input, Implementation::core, &report, failure)) {
      failure->error = frame.pam + ": " + failure->error;
      return false;
    }
    LandmarkFrame v;
    v.name = frame.name;
    if (!read_landmark_truth(frame.side, frame.input.kind, frame.pam, &v, failure)) return false;
    add_sightings(report, &v);
    match_landmarks(&v);
    add_rule_distances(frame.input, &v);
    out->frames.push_back(std::move(v));
    return true;
  };
  if (!for_each_corpus_frame(options.corpus, "", options.camera, &out->clean, view, f)) return false;
  summarize(out);
  return true;
}

}  // namespace eval
}  // namespace turf
