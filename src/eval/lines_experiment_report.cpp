// The outputs of the wall/line experiments (lines_experiment.hpp): JSON,
// markdown and CSV, built from the same summaries.
#include <cmath>

#include "eval/lines_experiment.hpp"
#include "eval/table.hpp"
#include "eval/thesis_tables.hpp"

namespace turf {
namespace eval {

namespace {

const char* rules_name(const LinesExperiment& e) { return e.options.thesis_rules ? "thesis" : "default"; }

std::string title(const LinesExperiment& e) {
  const LinesExperimentSpec& spec = lines_experiment(e.options.id);
  return std::string(spec.name) + " (" + spec.scenario + "), " + (e.clean ? "clean corpus" : "thesis-like noise") +
         ", " + rules_name(e) + " rules" +
         (e.options.camera == CameraSource::actual ? ", actual camera state (diagnostic)" : "");
}

// ------------------------------------------------------------------ exp1

struct Exp1Goals {
  bool mean_ok, sd_ok, zeta_ok;
};
Exp1Goals exp1_goals(const LinesSummary& s) {
  return {std::fabs(s.centre_error.mean()) <= 5.0, s.lambda.sd() <= 14.0, s.zeta.sd() <= 3.5};
}

std::string exp1_markdown(const LinesExperiment& e) {
  const LinesSummary& s = e.all;
  const Exp1Goals g = exp1_goals(s);
  Table t({"quantity", "thesis", "ours: mean", "ours: sd", "goal"});
  t.row({"lambda, line centre estimate [mm] (truth 400)", "366 / sd 14.0", fmt(s.lambda.mean(), 1),
         fmt(s.lambda.sd(), 1), "sd <= 14: " + goal(g.sd_ok)});
  t.row({"centre estimate - 400 [mm]", "-34", fmt(s.centre_error.mean(), 1), fmt(s.centre_error.sd(), 1),
         "abs(mean) <= 5: " + goal(g.mean_ok)});
  t.row({"lambda - matched edge [mm]", "-", fmt(s.lambda_error.mean(), 1), fmt(s.lambda_error.sd(), 1), ""});
  t.row({"zeta [deg] (truth -30)", "-27 / sd 3.5", fmt(s.zeta.mean(), 2), fmt(s.zeta.sd(), 2),
         "sd <= 3.5: " + goal(g.zeta_ok)});
  t.row({"zeta - truth [deg]", "+3", fmt(s.zeta_error.mean(), 2), fmt(s.zeta_error.sd(), 2), ""});
  return "**" + title(e) + "**: " + cell(s.views) + " views, j 9 in view in " + cell(s.in_view) + ", seen in " +
         cell(s.seen) + " (" + cell(s.matched_j) + " segments; " + cell(s.matched_other) +
         " matched to other lines, " + cell(s.unmatched) + " unmatched). " + field_side_summary(s) + "\n\n" +
         t.markdown();
}

std::string exp1_csv(const LinesExperiment& e) {
  const LinesSummary& s = e.all;
  Table t({"views", "in_view", "seen", "segments", "lambda_mean", "lambda_sd", "centre_error_mean", "centre_error_sd",
           "edge_error_mean", "edge_error_sd", "zeta_mean", "zeta_sd", "zeta_error_mean", "zeta_error_sd",
           "toward_right", "toward_checked"});
  t.row({cell(s.views), cell(s.in_view), cell(s.seen), cell(s.matched_j), fmt(s.lambda.mean(), 4),
         fmt(s.lambda.sd(), 4), fmt(s.centre_error.mean(), 4), fmt(s.centre_error.sd(), 4),
         fmt(s.lambda_error.mean(), 4), fmt(s.lambda_error.sd(), 4), fmt(s.zeta.mean(), 4), fmt(s.zeta.sd(), 4),
         fmt(s.zeta_error.mean(), 4), fmt(s.zeta_error.sd(), 4), cell(s.toward_right), cell(s.toward_checked)});
  return t.csv();
}

void exp1_json(const LinesExperiment& e, Json* out) {
  const Exp1Goals g = exp1_goals(e.all);
  (*out)["thesis"] = {{"lambda_mean_mm", kThesisExp1.lambda_mean_mm},
                      {"lambda_sd_mm", kThesisExp1.lambda_sd_mm},
                      {"zeta_mean_deg", kThesisExp1.zeta_mean_deg},
                      {"zeta_sd_deg", kThesisExp1.zeta_sd_deg}};
  (*out)["goals"] = {{"centre_mean_error_within_5_mm", g.mean_ok},
                     {"lambda_sd_within_14_mm", g.sd_ok},
                     {"zeta_sd_within_3.5_deg", g.zeta_ok}};
}

// ------------------------------------------------------------------ exp2

std::string exp2_markdown(const LinesExperiment& e) {
  Table t({"distance [mm]", "in view", "seen", "segments", "lambda mean", "lambda error mean", "lambda sd",
           "thesis sigma_lambda (4.3.12)", "zeta mean", "zeta sd", "thesis sigma_zeta (4.3.13)", "other / unmatched",
           "no threshold: n, lambda error mean, sd, zeta sd"});
  for (const auto& g : e.groups) {
    const double d = g.first;
    const LinesSummary& s = g.second;
    t.row({fmt(d, 0), cell(s.in_view), cell(s.seen) + "/" + cell(s.views), cell(s.matched_j), fmt(s.lambda.mean(), 1),
           fmt(s.lambda_error.mean(), 1), fmt(s.lambda.sd(), 1), fmt(thesis_sigma_lambda(d), 1),
           fmt(s.zeta.mean(), 2), fmt(s.zeta.sd(), 2), fmt(thesis_sigma_zeta(d), 2),
           cell(s.matched_other) + " / " + cell(s.unmatched),
           cell(s.nearest_lambda_error.n()) + ", " + fmt(s.nearest_lambda_error.mean(), 1) + ", " +
               fmt(s.nearest_lambda_error.sd(), 1) + ", " + fmt(s.nearest_zeta_error.sd(), 2)});
  }
  const LinesSummary& a = e.all;
  return "**" + title(e) + "**: touch line 1 (j 1), zeta 0; per distance " + cell(e.groups.begin()->second.views) +
         " views; lambda and zeta over the segments matched to j 1.\n\n" + t.markdown() +
         "\nAll distances: field_toward_robot right " + cell(a.toward_right) + "/" + cell(a.toward_checked) + " (" +
         percent(a.toward_right, a.toward_checked) + "); kind wall " + cell(a.kind_right) + ", line " +
         cell(a.kind_wrong) + ", unknown " + cell(a.kind_unknown) + ".\n";
}

std::string exp2_csv(const LinesExperiment& e) {
  Table t({"distance_mm", "views", "in_view", "seen", "segments", "lambda_mean", "lambda_error_mean", "lambda_sd",
           "lambda_error_rms", "thesis_sigma_lambda", "zeta_mean", "zeta_error_mean", "zeta_sd", "zeta_error_rms",
           "thesis_sigma_zeta", "other", "unmatched", "nearest_n", "nearest_lambda_error_mean",
           "nearest_lambda_error_sd", "nearest_zeta_error_mean", "nearest_zeta_error_sd"});
  for (const auto& g : e.groups) {
    const double d = g.first;
    const LinesSummary& s = g.second;
    t.row({fmt(d, 0), cell(s.views), cell(s.in_view), cell(s.seen), cell(s.matched_j), fmt(s.lambda.mean(), 4),
           fmt(s.lambda_error.mean(), 4), fmt(s.lambda.sd(), 4), fmt(s.lambda_error.rms(), 4),
           fmt(thesis_sigma_lambda(d), 4), fmt(s.zeta.mean(), 4), fmt(s.zeta_error.mean(), 4), fmt(s.zeta.sd(), 4),
           fmt(s.zeta_error.rms(), 4), fmt(thesis_sigma_zeta(d), 4), cell(s.matched_other), cell(s.unmatched),
           cell(s.nearest_lambda_error.n()), fmt(s.nearest_lambda_error.mean(), 4),
           fmt(s.nearest_lambda_error.sd(), 4), fmt(s.nearest_zeta_error.mean(), 4),
           fmt(s.nearest_zeta_error.sd(), 4)});
  }
  return t.csv();
}

void exp2_json(const LinesExperiment& e, Json* out) {
  Json rows = Json::array();
  for (const auto& g : e.groups) {
    Json row = summary_json(g.second);
    row["distance_mm"] = number(g.first);
    row["thesis_sigma_lambda_mm"] = num(thesis_sigma_lambda(g.first));
    row["thesis_sigma_zeta_deg"] = num(thesis_sigma_zeta(g.first));
    rows.push_back(std::move(row));
  }
  (*out)["distances"] = std::move(rows);
}

// ------------------------------------------------------------------ table51

const Table51Row* thesis_row(int d) {
  for (const Table51Row& r : kTable51) {
    if (r.d == d) return &r;
  }
  return nullptr;
}

// " (v)" beside our figure when the thesis has the row.
std::string thesis_cell(const Table51Row* t, double v, int decimals) {
  return t != nullptr ? " (" + fmt(v, decimals) + ")" : std::string();
}

constexpr int kTable51SeenGoal = 45;  // of 54 views at every d

std::string table51_markdown(const LinesExperiment& e) {
  Table t({"d [mm]", "views", "j 9 seen (thesis)", "j 9 visible", "seen, j 9 hidden", "other lines: segments (thesis)",
           "unmatched", "lambda mean (thesis)", "lambda sd (thesis)", "zeta mean (thesis)", "zeta sd (thesis)",
           "seen >= 45"});
  for (const auto& g : e.groups) {
    const int d = static_cast<int>(g.first);
    const LinesSummary& s = g.second;
    const Table51Row* r = thesis_row(d);
    t.row({d < 0 ? std::string("none") : cell(d), cell(s.views), cell(s.seen) + thesis_cell(r, r ? r->seen : 0, 0),
           cell(s.visible), cell(s.seen_hidden), cell(s.matched_other) + thesis_cell(r, r ? r->other : 0, 0),
           cell(s.unmatched), fmt(s.lambda.mean(), 0) + thesis_cell(r, r ? r->lambda_mean : 0, 0),
           fmt(s.lambda.sd(), 0) + thesis_cell(r, r ? r->lambda_sd : 0, 0),
           fmt(s.zeta.mean(), 1) + thesis_cell(r, r ? r->zeta_mean : 0, 1),
           fmt(s.zeta.sd(), 1) + thesis_cell(r, r ? r->zeta_sd : 0, 1), goal(s.seen >= kTable51SeenGoal)});
  }
  return "**" + title(e) +
         "**: penalty line 1 (j 9) 400 mm ahead, two robots d mm before it; lambda is the line-centre estimate; "
         "thesis in parentheses.\n\n" +
         t.markdown() + "\nAll d: " + field_side_summary(e.all) + "\n";
}

std::string table51_csv(const LinesExperiment& e) {
  Table t({"d_mm", "views", "seen", "visible", "seen_while_hidden", "other_segments", "other_views", "unmatched",
           "lambda_mean", "lambda_sd", "zeta_mean", "zeta_sd", "thesis_seen", "thesis_other", "thesis_lambda_mean",
           "thesis_lambda_sd", "thesis_zeta_mean", "thesis_zeta_sd"});
  for (const auto& g : e.groups) {
    const int d = static_cast<int>(g.first);
    const LinesSummary& s = g.second;
    const Table51Row* r = thesis_row(d);
    t.row({d < 0 ? std::string() : cell(d), cell(s.views), cell(s.seen), cell(s.visible), cell(s.seen_hidden),
           cell(s.matched_other), cell(s.other_views), cell(s.unmatched), fmt(s.lambda.mean(), 4),
           fmt(s.lambda.sd(), 4), fmt(s.zeta.mean(), 4), fmt(s.zeta.sd(), 4), r ? cell(r->seen) : "",
           r ? cell(r->other) : "", r ? fmt(r->lambda_mean, 1) : "", r ? fmt(r->lambda_sd, 1) : "",
           r ? fmt(r->zeta_mean, 1) : "", r ? fmt(r->zeta_sd, 1) : ""});
  }
  return t.csv();
}

void table51_json(const LinesExperiment& e, Json* out) {
  Json rows = Json::array();
  bool every_d = true;
  for (const auto& g : e.groups) {
    const int d = static_cast<int>(g.first);
    every_d = every_d && g.second.seen >= kTable51SeenGoal;
    Json row = summary_json(g.second);
    row["d_mm"] = d < 0 ? Json() : Json(d);
    if (const Table51Row* r = thesis_row(d)) {
      row["thesis"] = {{"seen", r->seen},           {"other_lines", r->other},      {"lambda_mean_mm", r->lambda_mean},
                       {"lambda_sd_mm", r->lambda_sd}, {"zeta_mean_deg", r->zeta_mean}, {"zeta_sd_deg", r->zeta_sd}};
    }
    rows.push_back(std::move(row));
  }
  (*out)["by_d"] = std::move(rows);
  (*out)["goals"] = {{"seen_in_45_of_54_at_every_d", every_d}};
}

}  // namespace

Json lines_experiment_json(const LinesExperiment& e) {
  const LinesExperimentSpec& spec = lines_experiment(e.options.id);
  Json out = {{"status", "ok"},
              {"experiment", spec.name},
              {"scenario", spec.scenario},
              {"corpus", e.options.corpus},
              {"clean", e.clean},
              {"rules", rules_name(e)},
              {"camera_state", e.options.camera == CameraSource::actual ? "actual" : "reading"},
              {"line_j", spec.line_j},
              {"all", summary_json(e.all)}};
  switch (e.options.id) {
    case LinesExperimentId::exp1: exp1_json(e, &out); break;
    case LinesExperimentId::exp2: exp2_json(e, &out); break;
    case LinesExperimentId::table51: table51_json(e, &out); break;
    case LinesExperimentId::kinds: kinds_json(e, &out); break;
  }
  return out;
}

std::string lines_experiment_markdown(const LinesExperiment& e) {
  switch (e.options.id) {
    case LinesExperimentId::exp1: return exp1_markdown(e);
    case LinesExperimentId::exp2: return exp2_markdown(e);
    case LinesExperimentId::table51: return table51_markdown(e);
    case LinesExperimentId::kinds: return kinds_markdown(e);
  }
  return "";
}

std::string lines_observations_csv(const LinesExperiment& e) {
  Table t({"frame", "reliability", "kind", "lambda_mm", "zeta_deg", "field_toward_robot", "matched", "j", "which",
           "truth_lambda_mm", "truth_zeta_deg", "cost", "lambda_error_mm", "zeta_error_deg", "centre_estimate_mm",
           "centre_error_mm", "toward_right", "lambda_nearest_edge", "x0", "y0", "x1", "y1"});
  for (const LinesView& v : e.views) {
    for (const KeptSegment& k : v.kept) {
      std::vector<std::string> row = {v.name,           cell(k.reliability), enum_name(k.kind),
                                      fmt(k.lambda_mm, 4), fmt(k.zeta_deg, 4), flag(k.toward),
                                      flag(k.matched)};
      const bool line = k.truth.kind == "line";
      if (k.matched) {
        row.insert(row.end(), {cell(k.truth.j), k.truth.which, fmt(k.truth.lambda_mm, 4), fmt(k.truth.zeta_deg, 4),
                               fmt(k.cost, 4), fmt(k.lambda_error(), 4), fmt(k.zeta_error(), 4),
                               line ? fmt(k.centre_estimate(), 4) : "",
                               line ? fmt(k.centre_estimate() - k.centre_truth_mm, 4) : "", flag(k.toward_right()),
                               k.lambda_nearest});
      } else {
        row.insert(row.end(), {"", "", "", "", fmt(k.cost, 4), "", "", "", "", "", ""});
      }
      for (double p : k.end_px) row.push_back(fmt(p, 4));
      t.row(std::move(row));
    }
  }
  return t.csv();
}

std::string lines_experiment_csv(const LinesExperiment& e) {
  switch (e.options.id) {
    case LinesExperimentId::exp1: return exp1_csv(e);
    case LinesExperimentId::exp2: return exp2_csv(e);
    case LinesExperimentId::table51: return table51_csv(e);
    case LinesExperimentId::kinds: return kinds_csv(e);
  }
  return "";
}

}  // namespace eval
}  // namespace turf
