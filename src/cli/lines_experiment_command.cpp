// turf lines-experiment exp1|exp2|table51 --corpus DIR [--rules default|thesis] [--csv FILE]
//                       [--observations FILE] [--markdown] [--actual-camera]
// The thesis's wall/line experiments (sec. 5.3.1 exp. 1 and 2, Table 5.1)
// on a rendered corpus: every frame of the scenario through the core's
// extract_lines, exactly as `turf lines` runs it (the camera state from the
// side file, the robot's reading), each kept segment matched to the truth.
// docs/accuracy.md gives the matching rule and the results.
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
#include "turf/lines.hpp"

namespace turf {
namespace cli {

namespace {

using sim::Json;

constexpr const char* kUsage =
    "usage: turf lines-experiment exp1|exp2|table51 --corpus DIR [--rules default|thesis] [--csv FILE] "
    "[--observations FILE] [--markdown] [--actual-camera]";

constexpr const char* kHelp = R"(turf lines-experiment: the thesis's wall/line experiments on a rendered corpus.

usage: turf lines-experiment EXPERIMENT --corpus DIR [options]

  exp1      scenario line400 (sec. 5.3.1 exp. 1): penalty line 1 (j 9) at 400 mm, -30 deg
  exp2      scenario touch (exp. 2): touch line 1 (j 1) at zeta 0, 100..1500 mm
  table51   scenario table51 (Table 5.1): j 9 400 mm ahead, two robots d mm before it
Options:
  --corpus DIR          a corpus from `turf corpus` (DIR/index.json)
  --rules default|thesis  kDefaultLineParams (default) or kThesisLineParams
  --csv FILE            the summary as CSV (exp2: one row per distance; table51: per d)
  --observations FILE   every kept segment as CSV (frame, match, errors)
  --markdown            the summary as markdown tables instead of JSON
  --actual-camera       a diagnostic: the side file's truth.camera (the actual head
                        angles and legs) instead of the robot's reading

Every frame goes through extract_lines with the side file's camera state (the
robot's reading). Kept: segments with reliability >= 10 and a usable
observation. Each is matched to the truth edge in view (segment_px not null;
painted lines: near or far edge, walls: base) minimising
|dlambda| / 50 mm + |dzeta| / 10 deg (dzeta wrapped to (-180, 180]); accepted
when that is below 3, else unmatched. Which edge of a painted line (they are
25 mm apart, within lambda's spread) comes from the image: the one whose true
image line passes nearer to the segment's endpoints. A painted line's centre
is estimated as lambda + 12.5 mm when field_toward_robot (a near edge),
lambda - 12.5 mm otherwise; field_toward_robot is right when it is true for a
near edge or a wall's base and false for a far edge. Seen: a view with a
segment matched to the line; visible: a view where some edge of it has
visible_px >= 10 (the truth's occlusion-aware length).
)";

constexpr int kMinReliability = 10;
constexpr double kLambdaScaleMm = 50.0, kZetaScaleDeg = 10.0, kAcceptCost = 3.0;
constexpr double kHalfLineMm = 12.5;
constexpr double kVisibleMinPx = 10.0;

double wrap_deg(double d) {
  double w = std::fmod(d + 180.0, 360.0);
  if (w <= 0) w += 360.0;
  return w - 180.0;  // (-180, 180]
}

// ------------------------------------------------------------------ frames and matching

struct TruthEdgeRef {
  int j;
  std::string kind, which;  // kind: wall / line
  double lambda_mm, zeta_deg, visible_px;
  bool in_image;  // segment_px is not null
  double seg[4];  // segment_px when in_image
};

struct Observation {
  double end_px[4];  // the segment's endpoints in the image
  int reliability;
  LineKind kind;
  double lambda_mm, zeta_deg;
  bool toward;
  bool matched;
  TruthEdgeRef truth;  // when matched (for a painted line: the edge the image says, see match())
  double cost;
  std::string lambda_nearest;  // a painted line's edge nearest in (lambda, zeta) alone
  double centre_truth_mm;  // the matched painted line's centre (when matched to a line)
  // A painted line's centre estimate (lambda +- 12.5 mm by field_toward_robot).
  double centre_estimate() const { return toward ? lambda_mm + kHalfLineMm : lambda_mm - kHalfLineMm; }
  bool toward_right() const { return toward == (truth.which != "far edge"); }
  double lambda_error() const { return lambda_mm - truth.lambda_mm; }
  double zeta_error() const { return wrap_deg(zeta_deg - truth.zeta_deg); }
};

struct FrameRun {
  std::string name;
  Json params;
  std::vector<TruthEdgeRef> edges;  // every edge of the lines in view, centres included
  std::vector<Observation> kept;
  bool sees(int j) const {
    for (const Observation& o : kept) {
      if (o.matched && o.truth.j == j) return true;
    }
    return false;
  }
  bool in_view(int j) const {
    for (const TruthEdgeRef& e : edges) {
      if (e.j == j && e.which != "centre" && e.in_image) return true;
    }
    return false;
  }
  bool visible(int j) const {
    for (const TruthEdgeRef& e : edges) {
      if (e.j == j && e.which != "centre" && e.in_image && e.visible_px >= kVisibleMinPx) return true;
    }
    return false;
  }
};

const char* kind_name(LineKind k) {
  return k == LineKind::wall ? "wall" : k == LineKind::line ? "line" : "unknown";
}

// The truth edges of a side file (in_image: those with an image segment).
bool truth_edges(const Json& side, std::vector<TruthEdgeRef>* out, std::string* error) {
  const Json* truth = side.find("truth");
  const Json* lines = truth != nullptr ? truth->find("lines") : nullptr;
  if (lines == nullptr || lines->type() != Json::Type::array) {
    *error = "side file without truth.lines";
    return false;
  }
  for (const Json& l : lines->items()) {
    const Json* j = l.find("j");
    const Json* kind = l.find("kind");
    const Json* edges = l.find("edges");
    if (j == nullptr || kind == nullptr || edges == nullptr) {
      *error = "truth line without j, kind or edges";
      return false;
    }
    for (const Json& e : edges->items()) {
      const Json* seg = e.find("segment_px");
      const Json* vis = e.find("visible_px");
      const Json* which = e.find("which");
      const Json* lambda = e.find("lambda_mm");
      const Json* zeta = e.find("zeta_deg");
      if (which == nullptr || lambda == nullptr || zeta == nullptr || !lambda->is_number() || !zeta->is_number()) {
        *error = "truth edge without which, lambda_mm or zeta_deg";
        return false;
      }
      if (vis == nullptr || !vis->is_number()) {
        *error = "truth edge without visible_px (a corpus rendered before it existed: make corpus)";
        return false;
      }
      TruthEdgeRef r{static_cast<int>(j->as_number()), kind->as_string(), which->as_string(),
                     lambda->as_number(), zeta->as_number(), vis->as_number(),
                     seg != nullptr && seg->type() == Json::Type::array && seg->items().size() == 4, {0, 0, 0, 0}};
      for (std::size_t k = 0; r.in_image && k < 4; ++k) r.seg[k] = seg->items()[k].as_number();
      out->push_back(r);
    }
  }
  return true;
}

// Distance (px) of the image point (x, y) from the line through segment s.
double distance_to_line(const double (&s)[4], double x, double y) {
  const double dx = s[2] - s[0], dy = s[3] - s[1], len = std::hypot(dx, dy);
  if (len == 0) return std::hypot(x - s[0], y - s[1]);
  return std::fabs((x - s[0]) * dy - (y - s[1]) * dx) / len;
}

// Step 1: the truth edge in view nearest in |dlambda| / 50 mm + |dzeta| /
// 10 deg (walls: base; painted lines: near or far edge), accepted below 3:
// this names the wall or line. Step 2, painted lines only: the two edges lie
// 25 mm apart, within the spread of lambda, so which of them the segment is
// comes from the image: the edge whose true image line passes nearer to the
// segment's two endpoints (sum of their distances).
void match(const std::vector<TruthEdgeRef>& edges, Observation* o) {
  o->matched = false;
  o->cost = kInf;
  o->centre_truth_mm = kNaN;
  for (const TruthEdgeRef& e : edges) {
    const bool candidate =
        e.in_image && (e.kind == "wall" ? e.which == "base" : (e.which == "near edge" || e.which == "far edge"));
    if (!candidate) continue;
    const double cost = std::fabs(o->lambda_mm - e.lambda_mm) / kLambdaScaleMm +
                        std::fabs(wrap_deg(o->zeta_deg - e.zeta_deg)) / kZetaScaleDeg;
    if (cost < o->cost) {
      o->cost = cost;
      o->truth = e;
    }
  }
  o->matched = o->cost < kAcceptCost;
  o->lambda_nearest = o->truth.which;
  if (o->matched && o->truth.kind == "line") {
    const int j = o->truth.j;
    double best = kInf;
    for (const TruthEdgeRef& e : edges) {
      if (e.j != j) continue;
      if (e.which == "centre") o->centre_truth_mm = e.lambda_mm;
      if (!e.in_image || (e.which != "near edge" && e.which != "far edge")) continue;
      const double d = distance_to_line(e.seg, o->end_px[0], o->end_px[1]) +
                       distance_to_line(e.seg, o->end_px[2], o->end_px[3]);
      if (d < best) {
        best = d;
        o->truth = e;
      }
    }
  }
}

// One frame through the core, as `turf lines FRAME.pam` runs it, and its
// kept segments matched to the truth.
bool run_frame(const std::string& dir, const std::string& name, const LineParams& params, bool use_actual_camera,
               LineWorkspace* workspace, FrameRun* out, std::string* status, std::string* error) {
  const std::string pam = dir + "/" + name + ".pam";
  Frame frame{};
  Status parse_status = Status::ok;
  if (!sim::read_frame(pam, &frame, error, &parse_status)) {
    *status = parse_status == Status::ok ? std::string("cannot_read") : status_name(parse_status);
    return false;
  }
  CameraOptions camera;
  if (use_actual_camera && !actual_camera(pam, &camera, error)) {
    *status = "bad_side_file";
    return false;
  }
  if (!camera_for_frame(pam, &camera, status, error)) return false;
  HeadAngles head{};
  LegHeights legs{};
  if (!to_core_camera(camera, &head, &legs, error)) {
    *status = status_name(Status::invalid_argument);
    return false;
  }
  CameraModel model{};
  CameraTransform transform{};
  Status s = make_camera_model(kErs1100Camera, camera.kind, &model);
  if (s == Status::ok) s = camera_transform(kErs1100, head, legs, &transform);
  if (s != Status::ok) {
    *status = status_name(s);
    *error = pam + ": " + camera_status_message(s);
    return false;
  }
  LineResult result{};
  s = extract_lines(frame, transform, model, params, workspace, &result);
  if (s != Status::ok) {
    *status = status_name(s);
    *error = pam + ": the wall/line step failed";
    return false;
  }
  // The side file again, whole: params and truth.
  sim::CameraState state;
  Json side;
  if (!sim::read_sidecar(sim::sidecar_path(pam), &state, &side, error)) {
    *status = "bad_side_file";
    return false;
  }
  out->name = name;
  const Json* p = side.find("params");
  out->params = p != nullptr ? *p : Json::object();
  if (!truth_edges(side, &out->edges, error)) {
    *status = "bad_side_file";
    *error = pam + ": " + *error;
    return false;
  }
  for (int k = 0; k < result.count; ++k) {
    const LineSegment& g = result.segments[k];
    const LineObservation& o = result.observations[k];
    if (o.status != Status::ok || g.reliability < kMinReliability) continue;
    Observation ob{};
    ob.end_px[0] = g.x0 / 256.0;
    ob.end_px[1] = g.y0 / 256.0;
    ob.end_px[2] = g.x1 / 256.0;
    ob.end_px[3] = g.y1 / 256.0;
    ob.reliability = g.reliability;
    ob.kind = g.kind;
    ob.lambda_mm = o.lambda / 16.0;
    ob.zeta_deg = angle_to_deg_q16(o.zeta) / 65536.0;
    ob.toward = o.field_toward_robot;
    match(out->edges, &ob);
    out->kept.push_back(ob);
  }
  return true;
}

// ------------------------------------------------------------------ summaries

// What a group of frames (one experiment, one distance, one d) measured of line j.
struct Summary {
  int views = 0, in_view = 0, visible = 0, seen = 0;
  int seen_hidden = 0;  // seen although no edge of j has visible_px >= 10: a false match
  int kept = 0, matched_j = 0, matched_other = 0, other_views = 0, unmatched = 0;
  int toward_checked = 0, toward_right = 0;
  // Segments matched to line j by the edge they matched: [0] near edge or
  // base, [1] far edge; and how many of them had field_toward_robot right.
  int edge_matched[2] = {0, 0}, edge_toward_right[2] = {0, 0};
  // The same with the edge nearest in (lambda, zeta) alone (step 1 of match()).
  int lambda_edge_matched[2] = {0, 0}, lambda_edge_toward_right[2] = {0, 0};
  int kind_right = 0, kind_wrong = 0, kind_unknown = 0;
  Stat lambda, lambda_error, centre, centre_error, zeta, zeta_error;
  // Without the acceptance threshold: every kept segment whose nearest truth
  // edge (step 1 of match()) belongs to line j, accepted or not.
  Stat nearest_lambda_error, nearest_zeta_error;
};

// Adds a frame; lambda statistics use the centre estimate for a painted line
// and lambda itself for a wall.
void add_frame(const FrameRun& f, int j, Summary* s) {
  ++s->views;
  s->in_view += f.in_view(j) ? 1 : 0;
  s->visible += f.visible(j) ? 1 : 0;
  s->seen += f.sees(j) ? 1 : 0;
  s->seen_hidden += f.sees(j) && !f.visible(j) ? 1 : 0;
  bool other = false;
  for (const Observation& o : f.kept) {
    ++s->kept;
    if (std::isfinite(o.cost) && o.truth.j == j) {
      s->nearest_lambda_error.add(o.lambda_error());
      s->nearest_zeta_error.add(o.zeta_error());
    }
    if (!o.matched) {
      ++s->unmatched;
      continue;
    }
    ++s->toward_checked;
    s->toward_right += o.toward_right() ? 1 : 0;
    const LineKind truth_kind = o.truth.kind == "wall" ? LineKind::wall : LineKind::line;
    if (o.kind == LineKind::unknown) {
      ++s->kind_unknown;
    } else if (o.kind == truth_kind) {
      ++s->kind_right;
    } else {
      ++s->kind_wrong;
    }
    if (o.truth.j != j) {
      ++s->matched_other;
      other = true;
      continue;
    }
    ++s->matched_j;
    const int far = o.truth.which == "far edge" ? 1 : 0;
    ++s->edge_matched[far];
    s->edge_toward_right[far] += o.toward_right() ? 1 : 0;
    const int lambda_far = o.lambda_nearest == "far edge" ? 1 : 0;
    ++s->lambda_edge_matched[lambda_far];
    s->lambda_edge_toward_right[lambda_far] += o.toward == (lambda_far == 0) ? 1 : 0;
    s->lambda_error.add(o.lambda_error());
    s->zeta.add(o.zeta_deg);
    s->zeta_error.add(o.zeta_error());
    if (o.truth.kind == "line") {
      s->centre.add(o.centre_estimate());
      s->centre_error.add(o.centre_estimate() - o.centre_truth_mm);
      s->lambda.add(o.centre_estimate());
    } else {
      s->lambda.add(o.lambda_mm);
    }
  }
  s->other_views += other ? 1 : 0;
}

Json summary_json(const Summary& s) {
  return Json::object()
      .set("views", Json::number(s.views))
      .set("in_view", Json::number(s.in_view))
      .set("visible", Json::number(s.visible))
      .set("seen", Json::number(s.seen))
      .set("seen_while_hidden", Json::number(s.seen_hidden))
      .set("kept_segments", Json::number(s.kept))
      .set("matched", Json::number(s.matched_j))
      .set("matched_other_lines", Json::number(s.matched_other))
      .set("views_with_other_lines", Json::number(s.other_views))
      .set("unmatched", Json::number(s.unmatched))
      .set("lambda_mm", stat_json(s.lambda))
      .set("lambda_error_mm", stat_json(s.lambda_error))
      .set("centre_error_mm", stat_json(s.centre_error))
      .set("zeta_deg", stat_json(s.zeta))
      .set("zeta_error_deg", stat_json(s.zeta_error))
      .set("nearest_lambda_error_mm", stat_json(s.nearest_lambda_error))
      .set("nearest_zeta_error_deg", stat_json(s.nearest_zeta_error))
      .set("field_toward_robot",
           Json::object()
               .set("right", Json::number(s.toward_right))
               .set("checked", Json::number(s.toward_checked))
               .set("line_near_or_base", Json::object()
                                             .set("right", Json::number(s.edge_toward_right[0]))
                                             .set("checked", Json::number(s.edge_matched[0])))
               .set("line_far", Json::object()
                                    .set("right", Json::number(s.edge_toward_right[1]))
                                    .set("checked", Json::number(s.edge_matched[1])))
               .set("line_edge_by_lambda_alone",
                    Json::object()
                        .set("near_right", Json::number(s.lambda_edge_toward_right[0]))
                        .set("near_checked", Json::number(s.lambda_edge_matched[0]))
                        .set("far_right", Json::number(s.lambda_edge_toward_right[1]))
                        .set("far_checked", Json::number(s.lambda_edge_matched[1]))))
      .set("kind", Json::object()
                       .set("right", Json::number(s.kind_right))
                       .set("wrong", Json::number(s.kind_wrong))
                       .set("unknown", Json::number(s.kind_unknown)));
}

// How often field_toward_robot was right for the penalty line's segments.
std::string field_side_summary(const Summary& s) {
  return "field_toward_robot of the j 9 segments: right for " + std::to_string(s.edge_toward_right[0]) + " of " +
         std::to_string(s.edge_matched[0]) + " near edges and " + std::to_string(s.edge_toward_right[1]) + " of " +
         std::to_string(s.edge_matched[1]) + " far edges (" +
         percent(s.edge_toward_right[0] + s.edge_toward_right[1], s.matched_j) + "; " +
         percent(s.lambda_edge_toward_right[0] + s.lambda_edge_toward_right[1], s.matched_j) +
         " against the edge nearest in (lambda, zeta) alone); of all matched segments " +
         std::to_string(s.toward_right) + "/" + std::to_string(s.toward_checked) + " (" +
         percent(s.toward_right, s.toward_checked) + ").";
}

double thesis_sigma_lambda(double l) { return 0.0002 * l * l - 0.0869 * l + 19.695; }  // (4.3.12)
double thesis_sigma_zeta(double l) { return 0.0000007 * l * l + 0.0007 * l + 3.3993; }  // (4.3.13)

// Table 5.1 of the thesis (spec sec. 5): d (-1: no robots), seen, other lines,
// lambda mean, sd, zeta mean, sd.
struct ThesisRow {
  int d, seen, other;
  double lambda_mean, lambda_sd, zeta_mean, zeta_sd;
};
constexpr ThesisRow kTable51[] = {
    {-1, 45, 10, 385, 29, -3.0, 3.1}, {0, 36, 16, 379, 22, -1.3, 4.1},   {50, 42, 16, 377, 30, -1.1, 5.3},
    {100, 35, 17, 382, 32, -2.4, 7.3}, {150, 33, 18, 399, 54, -2.8, 8.6}, {200, 32, 17, 376, 49, -1.4, 6.8},
    {250, 15, 8, 378, 28, -3.3, 4.0},
};

std::string observations_csv(const std::vector<FrameRun>& frames) {
  std::string out =
      "frame,reliability,kind,lambda_mm,zeta_deg,field_toward_robot,matched,j,which,truth_lambda_mm,truth_zeta_deg,"
      "cost,lambda_error_mm,zeta_error_deg,centre_estimate_mm,centre_error_mm,toward_right,lambda_nearest_edge,"
      "x0,y0,x1,y1\n";
  for (const FrameRun& f : frames) {
    for (const Observation& o : f.kept) {
      out += f.name + "," + std::to_string(o.reliability) + "," + kind_name(o.kind) + "," + fmt(o.lambda_mm, 4) + "," +
             fmt(o.zeta_deg, 4) + "," + (o.toward ? "1" : "0") + "," + (o.matched ? "1" : "0") + ",";
      if (o.matched) {
        const bool line = o.truth.kind == "line";
        out += std::to_string(o.truth.j) + "," + o.truth.which + "," + fmt(o.truth.lambda_mm, 4) + "," +
               fmt(o.truth.zeta_deg, 4) + "," + fmt(o.cost, 4) + "," + fmt(o.lambda_error(), 4) + "," +
               fmt(o.zeta_error(), 4) + "," + (line ? fmt(o.centre_estimate(), 4) : "") + "," +
               (line ? fmt(o.centre_estimate() - o.centre_truth_mm, 4) : "") + "," + (o.toward_right() ? "1" : "0") +
               "," + o.lambda_nearest;
      } else {
        out += ",,,," + fmt(o.cost, 4) + ",,,,,,";
      }
      for (double v : o.end_px) out += "," + fmt(v, 4);
      out += "\n";
    }
  }
  return out;
}

std::string goal(bool met) { return met ? "met" : "**missed**"; }

}  // namespace

int lines_experiment_command(int argc, char** argv) {
  std::string experiment, dir, csv, observations;
  bool markdown = false, thesis_rules = false, use_actual_camera = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--corpus" && has_value) {
      dir = argv[++i];
    } else if (a == "--rules" && has_value && (std::string(argv[i + 1]) == "default" ||
                                               std::string(argv[i + 1]) == "thesis")) {
      thesis_rules = std::string(argv[++i]) == "thesis";
    } else if (a == "--csv" && has_value) {
      csv = argv[++i];
    } else if (a == "--observations" && has_value) {
      observations = argv[++i];
    } else if (a == "--markdown") {
      markdown = true;
    } else if (a == "--actual-camera") {
      use_actual_camera = true;
    } else if ((a == "exp1" || a == "exp2" || a == "table51") && experiment.empty()) {
      experiment = a;
    } else {
      return fail(Status::invalid_argument, "unknown or incomplete argument " + a + "; " + kUsage, true);
    }
  }
  if (experiment.empty() || dir.empty()) return fail(Status::invalid_argument, kUsage, true);
  const std::string scenario = experiment == "exp1" ? "line400" : experiment == "exp2" ? "touch" : "table51";
  const int line_j = experiment == "exp2" ? 1 : 9;
  const LineParams params = thesis_rules ? kThesisLineParams : kDefaultLineParams;
  const char* rules_name = thesis_rules ? "thesis" : "default";

  std::string why, index_status;
  Json index;
  bool clean = false;
  if (!read_corpus_index(dir, &index, &clean, &index_status, &why)) return fail(index_status, why);
  const Json* list = index.find("frames");

  const auto workspace = std::make_unique<LineWorkspace>();
  std::vector<FrameRun> frames;
  for (const Json& entry : list->items()) {
    const Json* sc = entry.find("scenario");
    const Json* name = entry.find("name");
    if (sc == nullptr || name == nullptr || sc->as_string() != scenario) continue;
    FrameRun run;
    std::string status;
    if (!run_frame(dir, name->as_string(), params, use_actual_camera, workspace.get(), &run, &status, &why)) {
      return fail(status, why);
    }
    frames.push_back(std::move(run));
  }
  if (frames.empty()) return fail("no_frames", dir + ": no frames of scenario " + scenario);
  if (!observations.empty() && !write_file(observations, observations_csv(frames), &why)) {
    return fail("cannot_write", why);
  }

  // Groups: exp1 one; exp2 by distance_mm; table51 by d_mm (null first).
  std::map<double, Summary> groups;
  for (const FrameRun& f : frames) {
    double key = 0;
    if (experiment != "exp1") {
      const Json* k = f.params.find(experiment == "exp2" ? "distance_mm" : "d_mm");
      key = k != nullptr && k->is_number() ? k->as_number() : -1;
    }
    add_frame(f, line_j, &groups[key]);
  }
  Summary all;
  for (const FrameRun& f : frames) add_frame(f, line_j, &all);

  Json out = Json::object();
  out.set("status", Json::string("ok"))
      .set("experiment", Json::string(experiment))
      .set("scenario", Json::string(scenario))
      .set("corpus", Json::string(dir))
      .set("clean", Json::boolean(clean))
      .set("rules", Json::string(rules_name))
      .set("camera_state", Json::string(use_actual_camera ? "actual" : "reading"))
      .set("line_j", Json::number(line_j))
      .set("all", summary_json(all));
  std::string csv_text, md;
  const std::string title = std::string(experiment) + " (" + scenario + "), " + (clean ? "clean corpus" : "thesis-like noise") +
                            ", " + rules_name + " rules" +
                            (use_actual_camera ? ", actual camera state (diagnostic)" : "");

  if (experiment == "exp1") {
    const Summary& s = all;
    const bool mean_ok = std::fabs(s.centre_error.mean()) <= 5.0, sd_ok = s.lambda.sd() <= 14.0,
               zeta_ok = s.zeta.sd() <= 3.5;
    out.set("thesis", Json::object()
                          .set("lambda_mean_mm", Json::number(366))
                          .set("lambda_sd_mm", Json::number(14.0))
                          .set("zeta_mean_deg", Json::number(-27))
                          .set("zeta_sd_deg", Json::number(3.5)));
    out.set("goals", Json::object()
                         .set("centre_mean_error_within_5_mm", Json::boolean(mean_ok))
                         .set("lambda_sd_within_14_mm", Json::boolean(sd_ok))
                         .set("zeta_sd_within_3.5_deg", Json::boolean(zeta_ok)));
    md += "**" + title + "**: " + std::to_string(s.views) + " views, j 9 in view in " + std::to_string(s.in_view) +
          ", seen in " + std::to_string(s.seen) + " (" + std::to_string(s.matched_j) + " segments; " +
          std::to_string(s.matched_other) + " matched to other lines, " + std::to_string(s.unmatched) +
          " unmatched). " + field_side_summary(s) + "\n\n";
    md += "| quantity | thesis | ours: mean | ours: sd | goal |\n|---|---|---|---|---|\n";
    md += "| lambda, line centre estimate [mm] (truth 400) | 366 / sd 14.0 | " + fmt(s.lambda.mean(), 1) + " | " +
          fmt(s.lambda.sd(), 1) + " | sd <= 14: " + goal(sd_ok) + " |\n";
    md += "| centre estimate - 400 [mm] | -34 | " + fmt(s.centre_error.mean(), 1) + " | " + fmt(s.centre_error.sd(), 1) +
          " | abs(mean) <= 5: " + goal(mean_ok) + " |\n";
    md += "| lambda - matched edge [mm] | - | " + fmt(s.lambda_error.mean(), 1) + " | " + fmt(s.lambda_error.sd(), 1) +
          " | |\n";
    md += "| zeta [deg] (truth -30) | -27 / sd 3.5 | " + fmt(s.zeta.mean(), 2) + " | " + fmt(s.zeta.sd(), 2) +
          " | sd <= 3.5: " + goal(zeta_ok) + " |\n";
    md += "| zeta - truth [deg] | +3 | " + fmt(s.zeta_error.mean(), 2) + " | " + fmt(s.zeta_error.sd(), 2) + " | |\n";
    csv_text = "views,in_view,seen,segments,lambda_mean,lambda_sd,centre_error_mean,centre_error_sd,edge_error_mean,"
               "edge_error_sd,zeta_mean,zeta_sd,zeta_error_mean,zeta_error_sd,toward_right,toward_checked\n";
    csv_text += std::to_string(s.views) + "," + std::to_string(s.in_view) + "," + std::to_string(s.seen) + "," +
                std::to_string(s.matched_j) + "," + fmt(s.lambda.mean(), 4) + "," + fmt(s.lambda.sd(), 4) + "," +
                fmt(s.centre_error.mean(), 4) + "," + fmt(s.centre_error.sd(), 4) + "," + fmt(s.lambda_error.mean(), 4) +
                "," + fmt(s.lambda_error.sd(), 4) + "," + fmt(s.zeta.mean(), 4) + "," + fmt(s.zeta.sd(), 4) + "," +
                fmt(s.zeta_error.mean(), 4) + "," + fmt(s.zeta_error.sd(), 4) + "," + std::to_string(s.toward_right) +
                "," + std::to_string(s.toward_checked) + "\n";
  } else if (experiment == "exp2") {
    Json rows = Json::array();
    md += "**" + title + "**: touch line 1 (j 1), zeta 0; per distance " + std::to_string(groups.begin()->second.views) +
          " views; lambda and zeta over the segments matched to j 1.\n\n";
    md += "| distance [mm] | in view | seen | segments | lambda mean | lambda error mean | lambda sd | "
          "thesis sigma_lambda (4.3.12) | zeta mean | zeta sd | thesis sigma_zeta (4.3.13) | other / unmatched | "
          "no threshold: n, lambda error mean, sd, zeta sd |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    csv_text = "distance_mm,views,in_view,seen,segments,lambda_mean,lambda_error_mean,lambda_sd,lambda_error_rms,"
               "thesis_sigma_lambda,zeta_mean,zeta_error_mean,zeta_sd,zeta_error_rms,thesis_sigma_zeta,other,unmatched,"
               "nearest_n,nearest_lambda_error_mean,nearest_lambda_error_sd,nearest_zeta_error_mean,"
               "nearest_zeta_error_sd\n";
    for (const auto& g : groups) {
      const double d = g.first;
      const Summary& s = g.second;
      rows.push(summary_json(s).set("distance_mm", Json::number(d)).set("thesis_sigma_lambda_mm",
                                                                          num(thesis_sigma_lambda(d)))
                    .set("thesis_sigma_zeta_deg", num(thesis_sigma_zeta(d))));
      md += "| " + fmt(d, 0) + " | " + std::to_string(s.in_view) + " | " + std::to_string(s.seen) + "/" +
            std::to_string(s.views) + " | " +
            std::to_string(s.matched_j) + " | " + fmt(s.lambda.mean(), 1) + " | " + fmt(s.lambda_error.mean(), 1) +
            " | " + fmt(s.lambda.sd(), 1) + " | " + fmt(thesis_sigma_lambda(d), 1) + " | " + fmt(s.zeta.mean(), 2) +
            " | " + fmt(s.zeta.sd(), 2) + " | " + fmt(thesis_sigma_zeta(d), 2) + " | " +
            std::to_string(s.matched_other) + " / " + std::to_string(s.unmatched) + " | " +
            std::to_string(s.nearest_lambda_error.n()) + ", " + fmt(s.nearest_lambda_error.mean(), 1) + ", " +
            fmt(s.nearest_lambda_error.sd(), 1) + ", " + fmt(s.nearest_zeta_error.sd(), 2) + " |\n";
      csv_text += fmt(d, 0) + "," + std::to_string(s.views) + "," + std::to_string(s.in_view) + "," +
                  std::to_string(s.seen) + "," +
                  std::to_string(s.matched_j) + "," + fmt(s.lambda.mean(), 4) + "," + fmt(s.lambda_error.mean(), 4) +
                  "," + fmt(s.lambda.sd(), 4) + "," + fmt(s.lambda_error.rms(), 4) + "," +
                  fmt(thesis_sigma_lambda(d), 4) + "," + fmt(s.zeta.mean(), 4) + "," + fmt(s.zeta_error.mean(), 4) +
                  "," + fmt(s.zeta.sd(), 4) + "," + fmt(s.zeta_error.rms(), 4) + "," + fmt(thesis_sigma_zeta(d), 4) +
                  "," + std::to_string(s.matched_other) + "," + std::to_string(s.unmatched) + "," +
                  std::to_string(s.nearest_lambda_error.n()) + "," + fmt(s.nearest_lambda_error.mean(), 4) + "," +
                  fmt(s.nearest_lambda_error.sd(), 4) + "," + fmt(s.nearest_zeta_error.mean(), 4) + "," +
                  fmt(s.nearest_zeta_error.sd(), 4) + "\n";
    }
    out.set("distances", std::move(rows));
    md += "\nAll distances: field_toward_robot right " + std::to_string(all.toward_right) + "/" +
          std::to_string(all.toward_checked) + " (" + percent(all.toward_right, all.toward_checked) +
          "); kind wall " + std::to_string(all.kind_right) + ", line " + std::to_string(all.kind_wrong) + ", unknown " +
          std::to_string(all.kind_unknown) + ".\n";
  } else {
    Json rows = Json::array();
    bool every_d = true;
    md += "**" + title + "**: penalty line 1 (j 9) 400 mm ahead, two robots d mm before it; lambda is the line-centre "
          "estimate; thesis in parentheses.\n\n";
    md += "| d [mm] | views | j 9 seen (thesis) | j 9 visible | seen, j 9 hidden | other lines: segments (thesis) | "
          "unmatched | lambda mean (thesis) | lambda sd (thesis) | zeta mean (thesis) | zeta sd (thesis) | seen >= 45 |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    csv_text = "d_mm,views,seen,visible,seen_while_hidden,other_segments,other_views,unmatched,lambda_mean,lambda_sd,zeta_mean,zeta_sd,"
               "thesis_seen,thesis_other,thesis_lambda_mean,thesis_lambda_sd,thesis_zeta_mean,thesis_zeta_sd\n";
    for (const auto& g : groups) {
      const int d = static_cast<int>(g.first);
      const Summary& s = g.second;
      const ThesisRow* t = nullptr;
      for (const ThesisRow& r : kTable51) {
        if (r.d == d) t = &r;
      }
      const bool ok = s.seen >= 45;
      every_d = every_d && ok;
      Json row = summary_json(s);
      row.set("d_mm", d < 0 ? Json() : Json::number(d));
      if (t != nullptr) {
        row.set("thesis", Json::object()
                              .set("seen", Json::number(t->seen))
                              .set("other_lines", Json::number(t->other))
                              .set("lambda_mean_mm", Json::number(t->lambda_mean))
                              .set("lambda_sd_mm", Json::number(t->lambda_sd))
                              .set("zeta_mean_deg", Json::number(t->zeta_mean))
                              .set("zeta_sd_deg", Json::number(t->zeta_sd)));
      }
      rows.push(std::move(row));
      const auto th = [t](double v, int dec) { return t != nullptr ? " (" + fmt(v, dec) + ")" : std::string(); };
      md += "| " + (d < 0 ? std::string("none") : std::to_string(d)) + " | " + std::to_string(s.views) + " | " +
            std::to_string(s.seen) + th(t ? t->seen : 0, 0) + " | " + std::to_string(s.visible) + " | " +
            std::to_string(s.seen_hidden) + " | " +
            std::to_string(s.matched_other) + th(t ? t->other : 0, 0) + " | " + std::to_string(s.unmatched) + " | " +
            fmt(s.lambda.mean(), 0) + th(t ? t->lambda_mean : 0, 0) + " | " + fmt(s.lambda.sd(), 0) +
            th(t ? t->lambda_sd : 0, 0) + " | " + fmt(s.zeta.mean(), 1) + th(t ? t->zeta_mean : 0, 1) + " | " +
            fmt(s.zeta.sd(), 1) + th(t ? t->zeta_sd : 0, 1) + " | " + goal(ok) + " |\n";
      csv_text += (d < 0 ? std::string("") : std::to_string(d)) + "," + std::to_string(s.views) + "," +
                  std::to_string(s.seen) + "," + std::to_string(s.visible) + "," + std::to_string(s.seen_hidden) +
                  "," + std::to_string(s.matched_other) +
                  "," + std::to_string(s.other_views) + "," + std::to_string(s.unmatched) + "," +
                  fmt(s.lambda.mean(), 4) + "," + fmt(s.lambda.sd(), 4) + "," + fmt(s.zeta.mean(), 4) + "," +
                  fmt(s.zeta.sd(), 4) + "," + (t ? std::to_string(t->seen) : "") + "," +
                  (t ? std::to_string(t->other) : "") + "," + (t ? fmt(t->lambda_mean, 1) : "") + "," +
                  (t ? fmt(t->lambda_sd, 1) : "") + "," + (t ? fmt(t->zeta_mean, 1) : "") + "," +
                  (t ? fmt(t->zeta_sd, 1) : "") + "\n";
    }
    out.set("by_d", std::move(rows));
    out.set("goals", Json::object().set("seen_in_45_of_54_at_every_d", Json::boolean(every_d)));
    md += "\nAll d: " + field_side_summary(all) + "\n";
  }
  return emit_results(csv, csv_text, markdown, md, out);
}

}  // namespace cli
}  // namespace turf
