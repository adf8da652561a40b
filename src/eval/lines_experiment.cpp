#include "eval/lines_experiment.hpp"

#include <memory>

#include "eval/corpus_index.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace eval {

const LinesExperimentSpec kLinesExperiments[4] = {
    {LinesExperimentId::exp1, "exp1", "line400", 9, nullptr,
     "scenario line400 (sec. 5.3.1 exp. 1): penalty line 1 (j 9) at 400 mm, -30 deg", kMinReliability},
    {LinesExperimentId::exp2, "exp2", "touch", 1, "distance_mm",
     "scenario touch (exp. 2): touch line 1 (j 1) at zeta 0, 100..1500 mm", kMinReliability},
    {LinesExperimentId::table51, "table51", "table51", 9, "d_mm",
     "scenario table51 (Table 5.1): j 9 400 mm ahead, two robots d mm before it", kMinReliability},
    {LinesExperimentId::kinds, "kinds", "", 0, nullptr,
     "every frame: the kind of every usable segment against the wall or painted line it measures", 0},
};
const EnumName<LinesExperimentId> kLinesExperimentNames[4] = {{LinesExperimentId::exp1, "exp1"},
                                                              {LinesExperimentId::exp2, "exp2"},
                                                              {LinesExperimentId::table51, "table51"},
                                                              {LinesExperimentId::kinds, "kinds"}};

const LinesExperimentSpec& lines_experiment(LinesExperimentId id) { return kLinesExperiments[static_cast<int>(id)]; }

namespace {

// A kept segment: a usable observation and reliability >= min_reliability.
void keep_segments(const LineResult& r, int min_reliability, LinesView* v) {
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const LineObservation& o = r.observations[k];
    if (o.status != Status::ok || g.reliability < min_reliability) continue;
    KeptSegment s;
    s.end_px[0] = g.x0 / 256.0;
    s.end_px[1] = g.y0 / 256.0;
    s.end_px[2] = g.x1 / 256.0;
    s.end_px[3] = g.y1 / 256.0;
    s.reliability = g.reliability;
    s.kind = g.kind;
    s.lambda_mm = o.lambda / 16.0;
    s.zeta_deg = angle_to_deg_q16(o.zeta) / 65536.0;
    s.toward = o.field_toward_robot;
    match(v->edges, &s);
    v->kept.push_back(s);
  }
}

double group_key(const LinesExperimentSpec& spec, const LinesView& v) {
  double key = -1;
  if (spec.group_by == nullptr) return 0;
  return host::number_member(v.params, spec.group_by, &key) ? key : -1;
}

}  // namespace

bool run_lines_experiment(const LinesExperimentOptions& options, LinesExperiment* out, Failure* f) {
  const LinesExperimentSpec& spec = lines_experiment(options.id);
  out->options = options;
  const auto workspace = std::make_unique<LineWorkspace>();
  const auto view = [&](const CorpusFrame& frame, Failure* failure) {
    const FrameWithCamera& in = frame.input;
    LineResult result{};
    const Status s = extract_lines(in.frame, in.transform, in.model,
                                   options.thesis_rules ? kThesisLineParams : kDefaultLineParams, workspace.get(),
                                   &result);
    if (s != Status::ok) return fail(failure, s, frame.pam + ": the wall/line step failed");
    LinesView v;
    v.name = frame.name;
    const Json* params = host::member(frame.side, "params");
    v.params = params != nullptr ? *params : Json::object();
    std::string why;
    if (!truth_edges(frame.side, &v.edges, &why)) return fail(failure, "bad_side_file", frame.pam + ": " + why);
    keep_segments(result, spec.min_reliability, &v);
    out->views.push_back(std::move(v));
    return true;
  };
  if (!for_each_corpus_frame(options.corpus, spec.scenario, options.camera, &out->clean, view, f)) return false;
  for (const LinesView& v : out->views) {
    add_view(v, spec.line_j, &out->groups[group_key(spec, v)]);
    add_view(v, spec.line_j, &out->all);
  }
  return true;
}

}  // namespace eval
}  // namespace turf
