// turf robots-experiment --corpus DIR [--foot pixel|edge] [--markdown] [--csv FILE]
//                        [--observations FILE] [--actual-camera]
// The thesis's robot-distance experiment (sec. 5.3.2, Fig. 5.8/5.9) on a
// rendered corpus: every frame of scenario robot_ahead through the core's
// extract_robots, exactly as `turf robots FRAME.pam` runs it (the camera
// state from the side file, the robot's reading), the usable observation
// nearest the truth's contact point matched to it. docs/accuracy.md gives
// the results.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/experiment.hpp"
#include "sim/frame_files.hpp"
#include "sim/json.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace cli {

namespace {

using sim::Json;

constexpr const char* kUsage =
    "usage: turf robots-experiment --corpus DIR [--foot pixel|edge] [--markdown] [--csv FILE] "
    "[--observations FILE] [--actual-camera]";

constexpr const char* kHelp = R"(turf robots-experiment: the thesis's robot-distance experiment (sec. 5.3.2,
Fig. 5.8/5.9) on a rendered corpus.

usage: turf robots-experiment --corpus DIR [options]

Scenario robot_ahead: the observer at (-800, 0, 0), a robot facing it with its
nearest foot 100..1000 mm away (step 100), tilt -35..15 and pan -30..30 in
10 deg steps (42 views per distance).
Options:
  --corpus DIR          a corpus from `turf corpus` (DIR/index.json)
  --foot pixel|edge     the found foot's image point (default: kDefaultFootRule):
                        the first dark-green pixel's centre (the thesis), or where
                        the carpet begins (docs/robots.md)
  --csv FILE            the summary as CSV, one row per distance
  --observations FILE   every view as CSV (the truth, the matched robot, its errors)
  --markdown            the summary as markdown tables instead of JSON
  --actual-camera       a diagnostic: the side file's truth.camera (the actual head
                        angles and legs) instead of the robot's reading

Every frame goes through extract_robots with the side file's camera state
(the robot's reading). The truth distance is |contact_robot_mm| of the side
file's one robot (its footprint's point nearest the point below the
observer's lens, in the observer's robot frame). Of the robots found with a
usable observation, the one whose (x, y) is nearest that contact point is
matched (its distance_mm is the measurement, flagged or not); the others
count as other detections. Within 10%: |distance_mm - truth| <= 0.1 truth.
The goal (issue): within 10% from 200 to 1000 mm in >= 95% of the views with
the contact in the image (contact_px not null); also given: the share among
the views where the robot was found at all.
)";

constexpr double kWithin = 0.10;           // the thesis's target: 10% of the distance
constexpr double kGoalShare = 0.95;        // of the views with the contact in the image
constexpr double kGoalFromMm = 200, kGoalToMm = 1000;

// One view: its truth and the robot matched to it.
struct View {
  std::string name;
  double distance_mm = 0, tilt_deg = 0, pan_deg = 0;  // the scenario's parameters
  bool in_view = false;                                // truth.robots has the robot
  std::string truth_team;
  double truth_x = 0, truth_y = 0, truth_mm = 0;  // contact_robot_mm and its length
  bool contact_in_image = false;
  double contact_px[2] = {0, 0};
  Status tilt = Status::ok;
  int robots = 0, usable = 0;  // robots the step reported; with a usable observation
  bool matched = false;
  Team team = Team::red;
  int pixels = 0;
  double centre[2] = {0, 0};
  int foot[2] = {0, 0};
  bool found = false;
  double x_mm = 0, y_mm = 0, measured_mm = 0;
  int others = 0;  // usable observations not matched
  double error() const { return measured_mm - truth_mm; }
  bool within() const { return matched && std::fabs(error()) <= kWithin * truth_mm; }
  bool team_right() const { return truth_team == (team == Team::red ? "red" : "blue"); }
};

bool number_member(const Json& o, const char* key, double* out) {
  const Json* v = o.find(key);
  if (v == nullptr || !v->is_number()) return false;
  *out = v->as_number();
  return true;
}

bool pair_member(const Json& o, const char* key, double out[2], bool* present) {
  const Json* v = o.find(key);
  *present = false;
  if (v == nullptr || v->type() == Json::Type::null) return true;
  if (v->type() != Json::Type::array || v->items().size() != 2 || !v->items()[0].is_number() ||
      !v->items()[1].is_number()) {
    return false;
  }
  out[0] = v->items()[0].as_number();
  out[1] = v->items()[1].as_number();
  *present = true;
  return true;
}

// The side file's params and its one robot's truth.
bool read_truth(const Json& side, View* v, std::string* error) {
  const Json* params = side.find("params");
  if (params == nullptr || !number_member(*params, "distance_mm", &v->distance_mm)) {
    *error = "side file without params.distance_mm";
    return false;
  }
  number_member(*params, "tilt_deg", &v->tilt_deg);
  number_member(*params, "pan_deg", &v->pan_deg);
  const Json* truth = side.find("truth");
  const Json* robots = truth != nullptr ? truth->find("robots") : nullptr;
  if (robots == nullptr || robots->type() != Json::Type::array) {
    *error = "side file without truth.robots";
    return false;
  }
  if (robots->items().size() > 1) {
    *error = "more than one robot in truth.robots (robot_ahead has one)";
    return false;
  }
  if (robots->items().empty()) return true;
  const Json& r = robots->items()[0];
  double contact[2];
  bool have_contact = false;
  const Json* team = r.find("team");
  if (!pair_member(r, "contact_robot_mm", contact, &have_contact) || !have_contact ||
      !pair_member(r, "contact_px", v->contact_px, &v->contact_in_image) || team == nullptr ||
      team->type() != Json::Type::string) {
    *error = "truth robot without team, contact_robot_mm or contact_px";
    return false;
  }
  v->in_view = true;
  v->truth_team = team->as_string();
  v->truth_x = contact[0];
  v->truth_y = contact[1];
  v->truth_mm = std::hypot(contact[0], contact[1]);
  return true;
}

// One frame through the core, as `turf robots FRAME.pam` runs it. Returns the
// exit status of a failure (already printed), 0 on success.
int run_frame(const std::string& dir, const std::string& name, FootRule rule, bool use_actual_camera,
              FrameInput* input, RobotWorkspace* workspace, RobotResult* result, View* out) {
  const std::string pam = dir + "/" + name + ".pam";
  CameraOptions camera;
  std::string why;
  if (use_actual_camera && !actual_camera(pam, &camera, &why)) return fail("bad_side_file", why);
  if (const int rc = read_frame_input(pam, camera, input)) return rc;
  const Status s = extract_robots(input->frame, input->transform, input->model, rule, workspace, result);
  if (s != Status::ok) return fail(s, pam + ": the robot step failed");
  sim::CameraState state;
  Json side;
  if (!sim::read_sidecar(sim::sidecar_path(pam), &state, &side, &why)) return fail("bad_side_file", why);
  out->name = name;
  if (!read_truth(side, out, &why)) return fail("bad_side_file", pam + ": " + why);
  out->tilt = result->tilt;
  out->robots = result->count;
  double best = kInf;
  for (int k = 0; k < result->count; ++k) {
    const RobotObservation& o = result->observations[k];
    if (o.status != Status::ok) continue;
    ++out->usable;
    const double x = o.position.x / 16.0, y = o.position.y / 16.0;
    if (!out->in_view) continue;
    const double miss = std::hypot(x - out->truth_x, y - out->truth_y);
    if (miss >= best) continue;
    best = miss;
    const StickerBlob& b = result->blobs[k];
    const FootSearch& f = result->searches[k];
    out->matched = true;
    out->team = b.team;
    out->pixels = b.pixels;
    out->centre[0] = b.centre_x / 256.0;
    out->centre[1] = b.centre_y / 256.0;
    out->foot[0] = f.foot_x;
    out->foot[1] = f.foot_y;
    out->found = o.found;
    out->x_mm = x;
    out->y_mm = y;
    out->measured_mm = o.distance / 16.0;
  }
  out->others = out->usable - (out->matched ? 1 : 0);
  return 0;
}

// ------------------------------------------------------------------ summaries

struct Summary {
  int views = 0, in_view = 0, in_image = 0;
  int matched = 0, matched_in_image = 0;  // the robot found (a usable observation matched)
  int found_flag = 0, nearer_than = 0;    // of the matched: the foot found / "nearer than" the border pixel
  int within = 0, within_in_image = 0, within_found_flag = 0;
  int not_usable = 0;  // robot in view, reported, but no usable observation
  int others = 0, other_views = 0, wrong_team = 0;
  Stat truth, measured, error;
  Stat error_in_image;  // the views with the contact in the image
};

void add_view(const View& v, Summary* s) {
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

Json summary_json(const Summary& s) {
  return Json::object()
      .set("views", Json::number(s.views))
      .set("robot_in_view", Json::number(s.in_view))
      .set("contact_in_image", Json::number(s.in_image))
      .set("robot_found", Json::number(s.matched))
      .set("robot_found_contact_in_image", Json::number(s.matched_in_image))
      .set("found_flag", Json::number(s.found_flag))
      .set("nearer_than", Json::number(s.nearer_than))
      .set("within_10_percent", Json::number(s.within))
      .set("within_10_percent_contact_in_image", Json::number(s.within_in_image))
      .set("within_10_percent_found_flag", Json::number(s.within_found_flag))
      .set("reported_not_usable", Json::number(s.not_usable))
      .set("other_detections", Json::number(s.others))
      .set("views_with_other_detections", Json::number(s.other_views))
      .set("wrong_team", Json::number(s.wrong_team))
      .set("truth_mm", stat_json(s.truth))
      .set("measured_mm", stat_json(s.measured))
      .set("error_mm", stat_json(s.error))
      .set("error_contact_in_image_mm", stat_json(s.error_in_image));
}

std::string csv_row(const std::string& key, const Summary& s) {
  return key + "," + std::to_string(s.views) + "," + std::to_string(s.in_view) + "," + std::to_string(s.in_image) +
         "," + std::to_string(s.matched) + "," + std::to_string(s.matched_in_image) + "," +
         std::to_string(s.found_flag) + "," + std::to_string(s.nearer_than) + "," + fmt(s.truth.mean(), 4) + "," +
         fmt(s.measured.mean(), 4) + "," + fmt(s.measured.sd(), 4) + "," + fmt(s.error.mean(), 4) + "," +
         fmt(s.error.sd(), 4) + "," + fmt(s.error.rms(), 4) + "," + std::to_string(s.within) + "," +
         std::to_string(s.within_in_image) + "," + std::to_string(s.within_found_flag) + "," +
         std::to_string(s.not_usable) + "," + std::to_string(s.others) + "," + std::to_string(s.wrong_team) + "," +
         fmt(s.error_in_image.mean(), 4) + "," + fmt(s.error_in_image.sd(), 4) + "\n";
}

std::string md_row(const std::string& key, const Summary& s, bool per_distance) {
  return "| " + key + " | " + (per_distance ? fmt(s.truth.mean(), 1) : std::string("-")) + " | " +
         std::to_string(s.in_view) + " | " + std::to_string(s.in_image) + " | " + std::to_string(s.matched) + " | " +
         std::to_string(s.matched_in_image) + " | " + std::to_string(s.found_flag) + " / " +
         std::to_string(s.nearer_than) + " | " + (per_distance ? fmt(s.measured.mean(), 1) : std::string("-")) +
         " | " + (per_distance ? fmt(s.measured.sd(), 1) : std::string("-")) + " | " + fmt(s.error.mean(), 1) +
         " | " + fmt(s.error.sd(), 1) + " | " + fmt(s.error_in_image.mean(), 1) + ", " + fmt(s.error_in_image.sd(), 1) +
         " | " + std::to_string(s.within_in_image) + "/" + std::to_string(s.in_image) +
         " (" + percent(s.within_in_image, s.in_image) + ") | " + std::to_string(s.within) + "/" +
         std::to_string(s.matched) + " (" + percent(s.within, s.matched) + ") | " + std::to_string(s.within_in_image) +
         "/" + std::to_string(s.matched_in_image) + " (" + percent(s.within_in_image, s.matched_in_image) + ") | " +
         std::to_string(s.others) + " |\n";
}

std::string observations_csv(const std::vector<View>& views) {
  std::string out =
      "frame,distance_mm,tilt_deg,pan_deg,robot_in_view,truth_x_mm,truth_y_mm,truth_mm,contact_in_image,"
      "contact_x_px,contact_y_px,tilt_status,robots,usable,matched,team,team_right,pixels,centre_x_px,centre_y_px,"
      "foot_x_px,foot_y_px,found,x_mm,y_mm,measured_mm,error_mm,relative_error,within_10_percent,"
      "position_error_mm,other_detections\n";
  for (const View& v : views) {
    out += v.name + "," + fmt(v.distance_mm, 0) + "," + fmt(v.tilt_deg, 0) + "," + fmt(v.pan_deg, 0) + "," +
           (v.in_view ? "1" : "0") + ",";
    out += v.in_view ? fmt(v.truth_x, 4) + "," + fmt(v.truth_y, 4) + "," + fmt(v.truth_mm, 4) : std::string(",,");
    out += std::string(",") + (v.contact_in_image ? "1" : "0") + ",";
    out += v.contact_in_image ? fmt(v.contact_px[0], 4) + "," + fmt(v.contact_px[1], 4) : std::string(",");
    out += std::string(",") + status_name(v.tilt) + "," + std::to_string(v.robots) + "," + std::to_string(v.usable) +
           "," + (v.matched ? "1" : "0") + ",";
    if (v.matched) {
      out += std::string(v.team == Team::red ? "red" : "blue") + "," + (v.team_right() ? "1" : "0") + "," +
             std::to_string(v.pixels) + "," + fmt(v.centre[0], 4) + "," + fmt(v.centre[1], 4) + "," +
             std::to_string(v.foot[0]) + "," + std::to_string(v.foot[1]) + "," + (v.found ? "1" : "0") + "," +
             fmt(v.x_mm, 4) + "," + fmt(v.y_mm, 4) + "," + fmt(v.measured_mm, 4) + "," + fmt(v.error(), 4) + "," +
             fmt(v.error() / v.truth_mm, 4) + "," + (v.within() ? "1" : "0") + "," +
             fmt(std::hypot(v.x_mm - v.truth_x, v.y_mm - v.truth_y), 4);
    } else {
      out += ",,,,,,,,,,,,,,";
    }
    out += "," + std::to_string(v.others) + "\n";
  }
  return out;
}

std::string goal(bool met) { return met ? "met" : "**missed**"; }

}  // namespace

int robots_experiment_command(int argc, char** argv) {
  std::string dir, csv, observations;
  bool markdown = false, use_actual_camera = false;
  FootRule rule = kDefaultFootRule;
  bool pixel_rule = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--corpus" && has_value) {
      dir = argv[++i];
    } else if (a == "--foot" && has_value && parse_choice(argv[i + 1], "pixel", "edge", &pixel_rule)) {
      rule = pixel_rule ? FootRule::pixel : FootRule::edge;
      ++i;
    } else if (a == "--csv" && has_value) {
      csv = argv[++i];
    } else if (a == "--observations" && has_value) {
      observations = argv[++i];
    } else if (a == "--markdown") {
      markdown = true;
    } else if (a == "--actual-camera") {
      use_actual_camera = true;
    } else {
      return fail(Status::invalid_argument, "unknown or incomplete argument " + a + "; " + kUsage, true);
    }
  }
  if (dir.empty()) return fail(Status::invalid_argument, kUsage, true);
  const char* rule_name = rule == FootRule::pixel ? "pixel" : "edge";
  const std::string scenario = "robot_ahead";

  std::string why, index_status;
  Json index;
  bool clean = false;
  if (!read_corpus_index(dir, &index, &clean, &index_status, &why)) return fail(index_status, why);

  const auto input = std::make_unique<FrameInput>();
  const auto workspace = std::make_unique<RobotWorkspace>();
  const auto result = std::make_unique<RobotResult>();
  std::vector<View> views;
  for (const Json& entry : index.find("frames")->items()) {
    const Json* sc = entry.find("scenario");
    const Json* name = entry.find("name");
    if (sc == nullptr || name == nullptr || sc->as_string() != scenario) continue;
    View v;
    if (const int rc = run_frame(dir, name->as_string(), rule, use_actual_camera, input.get(), workspace.get(), result.get(), &v)) {
      return rc;
    }
    views.push_back(std::move(v));
  }
  if (views.empty()) return fail("no_frames", dir + ": no frames of scenario " + scenario);
  if (!observations.empty() && !write_file(observations, observations_csv(views), &why)) {
    return fail("cannot_write", why);
  }

  std::map<double, Summary> groups;
  Summary goal_range, all;
  for (const View& v : views) {
    add_view(v, &groups[v.distance_mm]);
    add_view(v, &all);
    if (v.distance_mm >= kGoalFromMm && v.distance_mm <= kGoalToMm) add_view(v, &goal_range);
  }
  const bool met = goal_range.in_image > 0 && goal_range.within_in_image >= kGoalShare * goal_range.in_image;

  Json rows = Json::array();
  std::string csv_text =
      "distance_mm,views,robot_in_view,contact_in_image,robot_found,robot_found_contact_in_image,found_flag,"
      "nearer_than,truth_mean,measured_mean,measured_sd,error_mean,error_sd,error_rms,within_10_percent,"
      "within_10_percent_contact_in_image,within_10_percent_found_flag,reported_not_usable,other_detections,"
      "wrong_team,error_contact_in_image_mean,error_contact_in_image_sd\n";
  const std::string title = scenario + ", " + (clean ? "clean corpus" : "thesis-like noise") + ", foot rule " +
                            rule_name + (rule == FootRule::pixel ? " (the thesis's)" : "") +
                            (use_actual_camera ? ", actual camera state (diagnostic)" : "");
  std::string md = "**" + title + "**: observer (-800, 0, 0), a robot facing it; " +
                   std::to_string(groups.begin()->second.views) +
                   " views per distance. Truth: |contact_robot_mm|; error: measured - truth; found / nearer than: "
                   "the matched robot's flag.\n\n";
  md += "| distance [mm] | truth mean [mm] | robot in view | contact in image | robot found | found, contact in image "
        "| found / nearer than | measured mean [mm] | measured sd [mm] | error mean [mm] | error sd [mm] | "
        "error mean, sd [mm]: contact in the image | "
        "within 10%, of views with the contact in the image | within 10%, of views with the robot found | "
        "within 10%, of views with the robot found and the contact in the image | other detections |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups) {
    rows.push(summary_json(g.second).set("distance_mm", Json::number(g.first)));
    md += md_row(fmt(g.first, 0), g.second, true);
    csv_text += csv_row(fmt(g.first, 0), g.second);
  }
  md += md_row("200..1000", goal_range, false);
  md += "\n200..1000 mm: within 10% in " + std::to_string(goal_range.within_in_image) + " of the " +
        std::to_string(goal_range.in_image) + " views with the contact in the image (" +
        percent(goal_range.within_in_image, goal_range.in_image, 1) + "; goal >= 95%: " + goal(met) + "), in " +
        std::to_string(goal_range.within) + " of the " + std::to_string(goal_range.matched) +
        " views where the robot was found (" + percent(goal_range.within, goal_range.matched, 1) + "), in " +
        std::to_string(goal_range.within_in_image) + " of the " + std::to_string(goal_range.matched_in_image) +
        " where it was found with the contact in the image (" +
        percent(goal_range.within_in_image, goal_range.matched_in_image, 1) + "). " +
        "Wrong team: " + std::to_string(all.wrong_team) + "; reported without a usable observation: " +
        std::to_string(all.not_usable) + " views (all distances).\n";

  Json out = Json::object();
  out.set("status", Json::string("ok"))
      .set("scenario", Json::string(scenario))
      .set("corpus", Json::string(dir))
      .set("clean", Json::boolean(clean))
      .set("foot", Json::string(rule_name))
      .set("camera_state", Json::string(use_actual_camera ? "actual" : "reading"))
      .set("distances", std::move(rows))
      .set("range_200_1000", summary_json(goal_range))
      .set("all", summary_json(all))
      .set("goals", Json::object().set("within_10_percent_in_95_percent_of_views_with_contact_in_image_200_1000",
                                       Json::boolean(met)));
  return emit_results(csv, csv_text, markdown, md, out);
}

}  // namespace cli
}  // namespace turf
