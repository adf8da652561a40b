// The outputs of the robot-distance experiment (robots_experiment.hpp).
#include <cmath>

#include "eval/robots_experiment.hpp"
#include "eval/table.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

namespace {

std::string title(const RobotsExperiment& e) {
  const FootRule rule = e.options.foot;
  return std::string("robot_ahead, ") + (e.clean ? "clean corpus" : "thesis-like noise") + ", foot rule " +
         enum_name(rule) + (rule == FootRule::pixel ? " (the thesis's)" : "") +
         (e.options.camera == CameraSource::actual ? ", actual camera state (diagnostic)" : "");
}

// "a/b (p%)"
std::string of(int a, int b) { return cell(a) + "/" + cell(b) + " (" + percent(a, b) + ")"; }

std::vector<std::string> markdown_row(const std::string& key, const RobotsSummary& s, bool per_distance) {
  return {key,
          per_distance ? fmt(s.truth.mean(), 1) : "-",
          cell(s.in_view),
          cell(s.in_image),
          cell(s.matched),
          cell(s.matched_in_image),
          cell(s.found_flag) + " / " + cell(s.nearer_than),
          per_distance ? fmt(s.measured.mean(), 1) : "-",
          per_distance ? fmt(s.measured.sd(), 1) : "-",
          fmt(s.error.mean(), 1),
          fmt(s.error.sd(), 1),
          fmt(s.error_in_image.mean(), 1) + ", " + fmt(s.error_in_image.sd(), 1),
          of(s.within_in_image, s.in_image),
          of(s.within, s.matched),
          of(s.within_in_image, s.matched_in_image),
          cell(s.others)};
}

}  // namespace

Json robots_experiment_json(const RobotsExperiment& e) {
  Json rows = Json::array();
  for (const auto& g : e.by_distance) {
    Json row = summary_json(g.second);
    row["distance_mm"] = number(g.first);
    rows.push_back(std::move(row));
  }
  return Json{{"status", "ok"},
              {"scenario", "robot_ahead"},
              {"corpus", e.options.corpus},
              {"clean", e.clean},
              {"foot", enum_name(e.options.foot)},
              {"camera_state", e.options.camera == CameraSource::actual ? "actual" : "reading"},
              {"distances", std::move(rows)},
              {"range_200_1000", summary_json(e.goal_range)},
              {"all", summary_json(e.all)},
              {"goals", {{"within_10_percent_in_95_percent_of_views_with_contact_in_image_200_1000", e.goal_met()}}}};
}

std::string robots_experiment_markdown(const RobotsExperiment& e) {
  Table t({"distance [mm]", "truth mean [mm]", "robot in view", "contact in image", "robot found",
           "found, contact in image", "found / nearer than", "measured mean [mm]", "measured sd [mm]",
           "error mean [mm]", "error sd [mm]", "error mean, sd [mm]: contact in the image",
           "within 10%, of views with the contact in the image", "within 10%, of views with the robot found",
           "within 10%, of views with the robot found and the contact in the image", "other detections"});
  for (const auto& g : e.by_distance) t.row(markdown_row(fmt(g.first, 0), g.second, true));
  t.row(markdown_row("200..1000", e.goal_range, false));
  const RobotsSummary& r = e.goal_range;
  return "**" + title(e) + "**: observer (-800, 0, 0), a robot facing it; " +
         cell(e.by_distance.begin()->second.views) +
         " views per distance. Truth: |contact_robot_mm|; error: measured - truth; found / nearer than: the matched "
         "robot's flag.\n\n" +
         t.markdown() + "\n200..1000 mm: within 10% in " + cell(r.within_in_image) + " of the " + cell(r.in_image) +
         " views with the contact in the image (" + percent(r.within_in_image, r.in_image, 1) +
         "; goal >= 95%: " + goal(e.goal_met()) + "), in " + cell(r.within) + " of the " + cell(r.matched) +
         " views where the robot was found (" + percent(r.within, r.matched, 1) + "), in " +
         cell(r.within_in_image) + " of the " + cell(r.matched_in_image) +
         " where it was found with the contact in the image (" + percent(r.within_in_image, r.matched_in_image, 1) +
         "). Wrong team: " + cell(e.all.wrong_team) + "; reported without a usable observation: " +
         cell(e.all.not_usable) + " views (all distances).\n";
}

std::string robots_experiment_csv(const RobotsExperiment& e) {
  Table t({"distance_mm", "views", "robot_in_view", "contact_in_image", "robot_found", "robot_found_contact_in_image",
           "found_flag", "nearer_than", "truth_mean", "measured_mean", "measured_sd", "error_mean", "error_sd",
           "error_rms", "within_10_percent", "within_10_percent_contact_in_image", "within_10_percent_found_flag",
           "reported_not_usable", "other_detections", "wrong_team", "error_contact_in_image_mean",
           "error_contact_in_image_sd"});
  for (const auto& g : e.by_distance) {
    const RobotsSummary& s = g.second;
    t.row({fmt(g.first, 0), cell(s.views), cell(s.in_view), cell(s.in_image), cell(s.matched),
           cell(s.matched_in_image), cell(s.found_flag), cell(s.nearer_than), fmt(s.truth.mean(), 4),
           fmt(s.measured.mean(), 4), fmt(s.measured.sd(), 4), fmt(s.error.mean(), 4), fmt(s.error.sd(), 4),
           fmt(s.error.rms(), 4), cell(s.within), cell(s.within_in_image), cell(s.within_found_flag),
           cell(s.not_usable), cell(s.others), cell(s.wrong_team), fmt(s.error_in_image.mean(), 4),
           fmt(s.error_in_image.sd(), 4)});
  }
  return t.csv();
}

std::string robots_observations_csv(const RobotsExperiment& e) {
  Table t({"frame", "distance_mm", "tilt_deg", "pan_deg", "robot_in_view", "truth_x_mm", "truth_y_mm", "truth_mm",
           "contact_in_image", "contact_x_px", "contact_y_px", "tilt_status", "robots", "usable", "matched", "team",
           "team_right", "pixels", "centre_x_px", "centre_y_px", "foot_x_px", "foot_y_px", "found", "x_mm", "y_mm",
           "measured_mm", "error_mm", "relative_error", "within_10_percent", "position_error_mm",
           "other_detections"});
  for (const RobotView& v : e.views) {
    std::vector<std::string> row = {v.name, fmt(v.distance_mm, 0), fmt(v.tilt_deg, 0), fmt(v.pan_deg, 0),
                                    flag(v.in_view)};
    if (v.in_view) {
      row.insert(row.end(), {fmt(v.truth_x, 4), fmt(v.truth_y, 4), fmt(v.truth_mm, 4)});
    } else {
      row.insert(row.end(), {"", "", ""});
    }
    row.push_back(flag(v.contact_in_image));
    if (v.contact_in_image) {
      row.insert(row.end(), {fmt(v.contact_px[0], 4), fmt(v.contact_px[1], 4)});
    } else {
      row.insert(row.end(), {"", ""});
    }
    row.insert(row.end(), {status_name(v.tilt), cell(v.robots), cell(v.usable), flag(v.matched)});
    if (v.matched) {
      row.insert(row.end(), {enum_name(v.team), flag(v.team_right()), cell(v.pixels), fmt(v.centre[0], 4),
                             fmt(v.centre[1], 4), cell(v.foot[0]), cell(v.foot[1]), flag(v.found), fmt(v.x_mm, 4),
                             fmt(v.y_mm, 4), fmt(v.measured_mm, 4), fmt(v.error(), 4), fmt(v.error() / v.truth_mm, 4),
                             flag(v.within()), fmt(std::hypot(v.x_mm - v.truth_x, v.y_mm - v.truth_y), 4)});
    } else {
      row.insert(row.end(), 15, "");
    }
    row.push_back(cell(v.others));
    t.row(std::move(row));
  }
  return t.csv();
}

}  // namespace eval
}  // namespace turf
