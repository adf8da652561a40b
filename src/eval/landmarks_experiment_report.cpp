// The outputs of the landmark accuracy experiment (landmarks_experiment.hpp).
#include <cmath>

#include "eval/landmarks_experiment.hpp"
#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

std::string title(const LandmarksExperiment& e) {
  return std::string("every frame, ") + (e.clean ? "clean corpus" : "thesis-like noise") +
         (e.options.camera == CameraSource::actual ? ", actual camera state (diagnostic)" : "");
}

// "a/b (p%)"
std::string of(int a, int b) { return cell(a) + "/" + cell(b) + " (" + percent(a, b, 1) + ")"; }

std::string band_label(int band) {
  const double from = kLandmarkBandFromMm[band];
  return band + 1 < kLandmarkBands ? fmt(from, 0) + "-" + fmt(kLandmarkBandFromMm[band + 1], 0) : fmt(from, 0) + "+";
}

Json counts_json(const std::map<std::string, int>& counts) {
  Json out = Json::object();
  for (const auto& c : counts) out[c.first] = c.second;
  return out;
}

std::string counts_text(const std::map<std::string, int>& counts) {
  std::string out;
  for (const auto& c : counts) out += (out.empty() ? "" : ", ") + c.first + " " + cell(c.second);
  return out.empty() ? "-" : out;
}

Json rules_json(const LandmarksSummary& s) {
  Json out = {{"compared", s.rules_compared}};
  for (int r = 0; r < kLandmarkRules; ++r) {
    out[kLandmarkRuleNames[r].name] = Json{{"median_abs_percent", num(100 * s.rule_abs[r].quantile(0.5))},
                                           {"p90_abs_percent", num(100 * s.rule_abs[r].quantile(0.9))},
                                           {"mean_percent", num(100 * s.rule_error[r].mean())}};
  }
  return out;
}

}  // namespace

Json summary_json(const LandmarksSummary& s) {
  return Json{{"pillars_in_view", s.in_view},
              {"found", s.found},
              {"right_identity", s.right},
              {"right_identity_share", share(s.right, s.found)},
              {"bearing_error_deg",
               {{"n", s.bearing_abs_deg.n()},
                {"median_abs", num(s.bearing_abs_deg.quantile(0.5))},
                {"p95_abs", num(s.bearing_abs_deg.quantile(0.95))}}},
              {"distance_error_percent",
               {{"n", s.error.n()},
                {"median_abs", num(100 * s.error_abs.quantile(0.5))},
                {"mean", num(100 * s.error.mean())},
                {"mean_abs", num(100 * s.error_abs.mean())},
                {"p95_abs", num(100 * s.error_abs.quantile(0.95))}}},
              {"within_10_percent", s.within},
              {"within_10_percent_of_in_view", share(s.within, s.in_view)},
              {"within_10_percent_of_found", share(s.within, s.found)},
              {"not_found", counts_json(s.missed)},
              {"rules", rules_json(s)}};
}

Json readings_json(const LandmarkReadings& r) {
  return Json{{"frames", r.frames},
              {"tilt_not_ok", r.tilt_not_ok},
              {"sightings", r.sightings},
              {"usable", r.usable},
              {"at_pillar_in_view", r.at_pillar_in_view},
              {"not_in_view", r.not_in_view},
              {"not_in_view_share", share(r.not_in_view, r.usable)},
              {"false_readings", r.false_readings},
              {"false_share", share(r.false_readings, r.usable)},
              {"frames_without_pillars", r.frames_without_pillars},
              {"frames_without_pillars_reporting", r.frames_without_pillars_reporting},
              {"unusable", counts_json(r.unusable)}};
}

std::vector<LandmarkGoal> LandmarksExperiment::goals() const {
  const LandmarksSummary& g = goal_range;
  const LandmarkReadings& r = readings;
  const double median = g.bearing_abs_deg.quantile(0.5), p95 = g.bearing_abs_deg.quantile(0.95);
  return {
      {"right_identity_400_1800", "right identity >= 99 % of the pillars found", of(g.right, g.found),
       g.found > 0 && g.right >= kLandmarkGoalIdentity * g.found},
      {"bearing_error_median_400_1800", "bearing error median <= 1 deg", fmt(median, 2) + " deg",
       median <= kLandmarkGoalBearingMedianDeg},
      {"bearing_error_p95_400_1800", "bearing error p95 <= 3 deg", fmt(p95, 2) + " deg",
       p95 <= kLandmarkGoalBearingP95Deg},
      {"within_10_percent_400_1800", "distance within 10 % in >= 90 % of the pillars in view", of(g.within, g.in_view),
       g.in_view > 0 && g.within >= kLandmarkGoalWithinShare * g.in_view},
      {"not_in_view", "readings of pillars not in view <= 1 % of the usable readings", of(r.not_in_view, r.usable),
       r.not_in_view <= kLandmarkGoalNotInViewShare * r.usable},
      {"frames_without_pillars_report_none", "frames with no pillar in the image report none",
       cell(r.frames_without_pillars_reporting) + " of " + cell(r.frames_without_pillars) + " frames",
       r.frames_without_pillars_reporting == 0},
  };
}

Json landmarks_experiment_json(const LandmarksExperiment& e) {
  Json bands = Json::array();
  for (int b = 0; b < kLandmarkBands; ++b) {
    Json row = {{"from_mm", number(kLandmarkBandFromMm[b])},
                {"to_mm", b + 1 < kLandmarkBands ? number(kLandmarkBandFromMm[b + 1]) : Json()}};
    row.update(summary_json(e.bands[b]));
    bands.push_back(std::move(row));
  }
  Json goals = Json::object();
  for (const LandmarkGoal& g : e.goals()) {
    goals[g.name] = Json{{"goal", g.goal}, {"measured", g.measured}, {"met", g.met}};
  }
  return Json{{"status", "ok"},
              {"corpus", e.options.corpus},
              {"clean", e.clean},
              {"camera_state", e.options.camera == CameraSource::actual ? "actual" : "reading"},
              {"bands", std::move(bands)},
              {"range_400_1800", summary_json(e.goal_range)},
              {"all", summary_json(e.all)},
              {"readings", readings_json(e.readings)},
              {"goals", std::move(goals)}};
}

namespace {

std::vector<std::string> markdown_row(const std::string& key, const LandmarksSummary& s) {
  return {key,
          cell(s.in_view),
          of(s.found, s.in_view),
          of(s.right, s.found),
          fmt(s.bearing_abs_deg.quantile(0.5), 2) + ", " + fmt(s.bearing_abs_deg.quantile(0.95), 2),
          fmt(100 * s.error_abs.quantile(0.5), 1) + ", " + fmt(100 * s.error.mean(), 1),
          of(s.within, s.in_view),
          of(s.within, s.found),
          counts_text(s.missed)};
}

std::vector<std::string> rules_row(const std::string& key, const LandmarksSummary& s) {
  std::vector<std::string> row = {key, cell(s.rules_compared)};
  for (int r = 0; r < kLandmarkRules; ++r) {
    row.push_back(fmt(100 * s.rule_abs[r].quantile(0.5), 1) + ", " + fmt(100 * s.rule_abs[r].quantile(0.9), 1) + ", " +
                  fmt(100 * s.rule_error[r].mean(), 1));
  }
  return row;
}

}  // namespace

std::string landmarks_experiment_markdown(const LandmarksExperiment& e) {
  Table t({"distance [mm]", "pillars in view", "found", "right identity, of found", "bearing error median, p95 [deg]",
           "distance error median abs, mean [%]", "within 10 %, of in view", "within 10 %, of found",
           "not found: why"});
  std::vector<std::string> rule_columns = {"distance [mm]", "sightings compared"};
  for (const auto& r : kLandmarkRuleNames) rule_columns.push_back(std::string(r.name) + ": median, p90 abs, mean [%]");
  Table rules(rule_columns);
  for (int b = 0; b < kLandmarkBands; ++b) {
    t.row(markdown_row(band_label(b), e.bands[b]));
    rules.row(rules_row(band_label(b), e.bands[b]));
  }
  t.row(markdown_row("**400-1800**", e.goal_range));
  t.row(markdown_row("all", e.all));
  rules.row(rules_row("**400-1800**", e.goal_range));
  rules.row(rules_row("all", e.all));
  Table goals({"goal (issue)", "measured", "met"});
  for (const LandmarkGoal& g : e.goals()) goals.row({g.goal, g.measured, goal(g.met)});
  const LandmarkReadings& r = e.readings;
  return "**" + title(e) + "**: " + cell(r.frames) + " frames; a pillar is in view when both its bands are wholly " +
         "inside the image; found: a usable reading within 10 deg of its bearing.\n\n" +
         t.markdown() + "\nUsable readings " + cell(r.usable) + " (of " + cell(r.sightings) + " sightings): at a " +
         "pillar in view " + cell(r.at_pillar_in_view) + ", not in view " + of(r.not_in_view, r.usable) +
         ", false (naming a pillar not in the image or more than 10 deg off it) " + of(r.false_readings, r.usable) +
         ". Frames with no pillar in the image: " + cell(r.frames_without_pillars) + ", reporting a usable reading: " +
         cell(r.frames_without_pillars_reporting) + ". Unusable sightings: " + counts_text(r.unusable) +
         "; image tilt not ok in " + cell(r.tilt_not_ok) + " frames.\n\n" + goals.markdown() +
         "\nThe reference's distance rules on the found sightings (median and p90 of |relative error|, mean "
         "relative error):\n\n" + rules.markdown();
}

std::string landmarks_experiment_csv(const LandmarksExperiment& e) {
  std::vector<std::string> columns = {"from_mm",
                                      "to_mm",
                                      "pillars_in_view",
                                      "found",
                                      "right_identity",
                                      "bearing_error_median_deg",
                                      "bearing_error_p95_deg",
                                      "distance_error_median_abs_percent",
                                      "distance_error_mean_percent",
                                      "within_10_percent",
                                      "rules_compared"};
  for (const auto& r : kLandmarkRuleNames) {
    for (const char* what : {"_median_percent", "_p90_percent", "_mean_percent"}) {
      columns.push_back(r.name + std::string(what));
    }
  }
  Table t(columns);
  for (int b = 0; b < kLandmarkBands; ++b) {
    const LandmarksSummary& s = e.bands[b];
    std::vector<std::string> row = {fmt(kLandmarkBandFromMm[b], 0),
                                    b + 1 < kLandmarkBands ? fmt(kLandmarkBandFromMm[b + 1], 0) : "",
                                    cell(s.in_view),
                                    cell(s.found),
                                    cell(s.right),
                                    fmt(s.bearing_abs_deg.quantile(0.5), 4),
                                    fmt(s.bearing_abs_deg.quantile(0.95), 4),
                                    fmt(100 * s.error_abs.quantile(0.5), 4),
                                    fmt(100 * s.error.mean(), 4),
                                    cell(s.within),
                                    cell(s.rules_compared)};
    for (int r = 0; r < kLandmarkRules; ++r) {
      row.push_back(fmt(100 * s.rule_abs[r].quantile(0.5), 4));
      row.push_back(fmt(100 * s.rule_abs[r].quantile(0.9), 4));
      row.push_back(fmt(100 * s.rule_error[r].mean(), 4));
    }
    t.row(std::move(row));
  }
  return t.csv();
}

namespace {

// A row's truth cells: the pillar, its distance and bearing, in image, in view.
void truth_cells(const LandmarkFrame& frame, int k, std::vector<std::string>* row) {
  if (k < 0) {
    row->insert(row->end(), 5, "");
    return;
  }
  const PillarTruth& p = frame.pillars[k];
  row->insert(row->end(), {cell(k), fmt(p.distance_mm, 4), fmt(p.bearing_deg, 4), flag(p.in_image), flag(p.in_view)});
}

void seen_cells(const LandmarkFrame& frame, const LandmarkSeen& s, std::vector<std::string>* row) {
  row->insert(row->end(), {cell(s.landmark), status_name(s.status)});
  if (!s.usable()) {
    row->insert(row->end(), 9, "");
    return;
  }
  row->insert(row->end(), {fmt(s.distance_mm, 4), fmt(s.bearing_deg, 4), flag(s.named_right)});
  if (s.pillar >= 0) {
    const PillarTruth& p = frame.pillars[s.pillar];
    const double e = (s.distance_mm - p.distance_mm) / p.distance_mm;
    row->insert(row->end(), {fmt(bearing_difference_deg(s.bearing_deg, p.bearing_deg), 4), fmt(100 * e, 4),
                             flag(std::fabs(e) <= kLandmarkWithin)});
    for (const double d : s.rule_mm) row->push_back(fmt(d, 4));
  } else {
    row->insert(row->end(), 6, "");
  }
}

}  // namespace

std::string landmarks_observations_csv(const LandmarksExperiment& e) {
  Table t({"frame", "pillar", "truth_distance_mm", "truth_bearing_deg", "in_image", "in_view", "landmark", "status",
           "distance_mm", "bearing_deg", "named_right", "bearing_error_deg", "distance_error_percent",
           "within_10_percent", "height_mm", "boundary_mm", "width_mm"});
  for (const LandmarkFrame& frame : e.frames) {
    for (const LandmarkSeen& s : frame.seen) {
      std::vector<std::string> row = {frame.name};
      const int k = s.pillar >= 0 ? s.pillar : (s.landmark >= 0 && s.landmark < kLandmarkCount ? s.landmark : -1);
      truth_cells(frame, k, &row);
      seen_cells(frame, s, &row);
      t.row(std::move(row));
    }
    for (int k = 0; k < kLandmarkCount; ++k) {  // the pillars in view no sighting names
      bool named = false;
      for (const LandmarkSeen& s : frame.seen) named = named || s.landmark == k || s.pillar == k;
      if (!frame.pillars[k].in_view || named) continue;
      std::vector<std::string> row = {frame.name};
      truth_cells(frame, k, &row);
      row.insert(row.end(), 11, "");
      t.row(std::move(row));
    }
  }
  return t.csv();
}

}  // namespace eval
}  // namespace turf
