#include "eval/robots_experiment.hpp"

#include <cmath>
#include <memory>

#include "eval/corpus_index.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

bool RobotView::within() const { return matched && std::fabs(error()) <= kRobotWithin * truth_mm; }
bool RobotView::team_right() const { return truth_team == enum_name(team); }

namespace {

// A pair [a, b] of numbers, or null (*present false); false when neither.
bool pair_member(const Json& o, const char* key, double out[2], bool* present) {
  const Json* v = host::member(o, key);
  *present = false;
  if (v == nullptr || v->is_null()) return true;
  if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) return false;
  out[0] = (*v)[0].get<double>();
  out[1] = (*v)[1].get<double>();
  *present = true;
  return true;
}

bool read_truth_robot(const Json& r, RobotView* v, std::string* error) {
  double contact[2];
  bool have_contact = false;
  const Json* team = host::member(r, "team");
  if (!pair_member(r, "contact_robot_mm", contact, &have_contact) || !have_contact ||
      !pair_member(r, "contact_px", v->contact_px, &v->contact_in_image) || team == nullptr || !team->is_string()) {
    *error = "truth robot without team, contact_robot_mm or contact_px";
    return false;
  }
  v->in_view = true;
  v->truth_team = team->get<std::string>();
  v->truth_x = contact[0];
  v->truth_y = contact[1];
  v->truth_mm = std::hypot(contact[0], contact[1]);
  return true;
}

}  // namespace

bool read_robot_truth(const Json& side, RobotView* v, std::string* error) {
  const Json* params = host::member(side, "params");
  if (params == nullptr || !host::number_member(*params, "distance_mm", &v->distance_mm)) {
    *error = "side file without params.distance_mm";
    return false;
  }
  host::number_member(*params, "tilt_deg", &v->tilt_deg);
  host::number_member(*params, "pan_deg", &v->pan_deg);
  const Json* truth = host::member(side, "truth");
  const Json* robots = truth != nullptr ? host::member(*truth, "robots") : nullptr;
  if (robots == nullptr || !robots->is_array()) {
    *error = "side file without truth.robots";
    return false;
  }
  if (robots->size() > 1) {
    *error = "more than one robot in truth.robots (robot_ahead has one)";
    return false;
  }
  return robots->empty() || read_truth_robot((*robots)[0], v, error);
}

void match_robot(const RobotResult& result, RobotView* v) {
  v->tilt = result.tilt;
  v->robots = result.count;
  double best = kInf;
  for (int k = 0; k < result.count; ++k) {
    const RobotObservation& o = result.observations[k];
    if (o.status != Status::ok) continue;
    ++v->usable;
    const double x = o.position.x / 16.0, y = o.position.y / 16.0;
    if (!v->in_view) continue;
    const double miss = std::hypot(x - v->truth_x, y - v->truth_y);
    if (miss >= best) continue;
    best = miss;
    const StickerBlob& b = result.blobs[k];
    const FootSearch& fs = result.searches[k];
    v->matched = true;
    v->team = b.team;
    v->pixels = b.pixels;
    v->centre[0] = b.centre_x / 256.0;
    v->centre[1] = b.centre_y / 256.0;
    v->foot[0] = fs.foot_x;
    v->foot[1] = fs.foot_y;
    v->found = o.found;
    v->x_mm = x;
    v->y_mm = y;
    v->measured_mm = o.distance / 16.0;
  }
  v->others = v->usable - (v->matched ? 1 : 0);
}

void add_view(const RobotView& v, RobotsSummary* s) {
  ++s->views;
  s->in_view += v.in_view ? 1 : 0;
  s->in_image += v.contact_in_image ? 1 : 0;
  s->others += v.others;
  s->other_views += v.others > 0 ? 1 : 0;
  s->not_usable += v.in_view && v.robots > 0 && v.usable == 0 ? 1 : 0;
  if (!v.matched) return;
  ++s->matched;
  s->matched_in_image += v.contact_in_image ? 1 : 0;
  s->found_flag += v.found ? 1 : 0;
  s->nearer_than += v.found ? 0 : 1;
  s->wrong_team += v.team_right() ? 0 : 1;
  s->within += v.within() ? 1 : 0;
  s->within_in_image += v.within() && v.contact_in_image ? 1 : 0;
  s->within_found_flag += v.within() && v.found ? 1 : 0;
  s->truth.add(v.truth_mm);
  s->measured.add(v.measured_mm);
  s->error.add(v.error());
  if (v.contact_in_image) s->error_in_image.add(v.error());
}

Json summary_json(const RobotsSummary& s) {
  return Json{{"views", s.views},
              {"robot_in_view", s.in_view},
              {"contact_in_image", s.in_image},
              {"robot_found", s.matched},
              {"robot_found_contact_in_image", s.matched_in_image},
              {"found_flag", s.found_flag},
              {"nearer_than", s.nearer_than},
              {"within_10_percent", s.within},
              {"within_10_percent_contact_in_image", s.within_in_image},
              {"within_10_percent_found_flag", s.within_found_flag},
              {"reported_not_usable", s.not_usable},
              {"other_detections", s.others},
              {"views_with_other_detections", s.other_views},
              {"wrong_team", s.wrong_team},
              {"truth_mm", stat_json(s.truth)},
              {"measured_mm", stat_json(s.measured)},
              {"error_mm", stat_json(s.error)},
              {"error_contact_in_image_mm", stat_json(s.error_in_image)}};
}

bool RobotsExperiment::goal_met() const {
  return goal_range.in_image > 0 && goal_range.within_in_image >= kRobotGoalShare * goal_range.in_image;
}

bool run_robots_experiment(const RobotsExperimentOptions& options, RobotsExperiment* out, Failure* f) {
  out->options = options;
  const auto workspace = std::make_unique<RobotWorkspace>();
  const auto result = std::make_unique<RobotResult>();
  const auto view = [&](const CorpusFrame& frame, Failure* failure) {
    const FrameWithCamera& in = frame.input;
    const Status s = extract_robots(in.frame, in.transform, in.model, options.foot, workspace.get(), result.get());
    if (s != Status::ok) return fail(failure, s, frame.pam + ": the robot step failed");
    RobotView v;
    v.name = frame.name;
    std::string why;
    if (!read_robot_truth(frame.side, &v, &why)) return fail(failure, "bad_side_file", frame.pam + ": " + why);
    match_robot(*result, &v);
    out->views.push_back(std::move(v));
    return true;
  };
  if (!for_each_corpus_frame(options.corpus, "robot_ahead", options.camera, &out->clean, view, f)) return false;
  for (const RobotView& v : out->views) {
    add_view(v, &out->by_distance[v.distance_mm]);
    add_view(v, &out->all);
    if (v.distance_mm >= kRobotGoalFromMm && v.distance_mm <= kRobotGoalToMm) add_view(v, &out->goal_range);
  }
  return true;
}

}  // namespace eval
}  // namespace turf
