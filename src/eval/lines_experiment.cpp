#include "eval/lines_experiment.hpp"

#include <memory>

#include "eval/corpus_index.hpp"
#include "host/frame_files.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace eval {

const LinesExperimentSpec kLinesExperiments[3] = {
    {LinesExperimentId::exp1, "exp1", "line400", 9, nullptr,
     "scenario line400 (sec. 5.3.1 exp. 1): penalty line 1 (j 9) at 400 mm, -30 deg"},
    {LinesExperimentId::exp2, "exp2", "touch", 1, "distance_mm",
     "scenario touch (exp. 2): touch line 1 (j 1) at zeta 0, 100..1500 mm"},
    {LinesExperimentId::table51, "table51", "table51", 9, "d_mm",
     "scenario table51 (Table 5.1): j 9 400 mm ahead, two robots d mm before it"},
};
const EnumName<LinesExperimentId> kLinesExperimentNames[3] = {
    {LinesExperimentId::exp1, "exp1"}, {LinesExperimentId::exp2, "exp2"}, {LinesExperimentId::table51, "table51"}};

const LinesExperimentSpec& lines_experiment(LinesExperimentId id) { return kLinesExperiments[static_cast<int>(id)]; }

namespace {

// A kept segment: reliability >= kMinReliability and a usable observation.
void keep_segments(const LineResult& r, LinesView* v) {
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const LineObservation& o = r.observations[k];
    if (o.status != Status::ok || g.reliability < kMinReliability) continue;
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

bool run_view(const std::string& name, const std::string& pam, const LinesExperimentOptions& o,
              FrameWithCamera* input, LineWorkspace* workspace, LinesView* out, Failure* f) {
  if (!load_frame(pam, CameraOptions{}, o.camera, input, f)) return false;
  LineResult result{};
  const Status s = extract_lines(input->frame, input->transform, input->model,
                                 o.thesis_rules ? kThesisLineParams : kDefaultLineParams, workspace, &result);
  if (s != Status::ok) return fail(f, s, pam + ": the wall/line step failed");
  host::CameraState state;
  Json side;
  std::string why;
  if (!host::read_sidecar(host::sidecar_path(pam), &state, &side, &why)) return fail(f, "bad_side_file", why);
  out->name = name;
  const Json* params = host::member(side, "params");
  out->params = params != nullptr ? *params : Json::object();
  if (!truth_edges(side, &out->edges, &why)) return fail(f, "bad_side_file", pam + ": " + why);
  keep_segments(result, out);
  return true;
}

double group_key(const LinesExperimentSpec& spec, const LinesView& v) {
  double key = -1;
  if (spec.group_by == nullptr) return 0;
  return host::number_member(v.params, spec.group_by, &key) ? key : -1;
}

}  // namespace

bool run_lines_experiment(const LinesExperimentOptions& options, LinesExperiment* out, Failure* f) {
  const LinesExperimentSpec& spec = lines_experiment(options.id);
  CorpusIndex index;
  if (!read_corpus_index(options.corpus, &index, f)) return false;
  out->options = options;
  out->clean = index.clean;
  const auto input = std::make_unique<FrameWithCamera>();
  const auto workspace = std::make_unique<LineWorkspace>();
  for (const std::string& name : index.names_of(spec.scenario)) {
    LinesView v;
    if (!run_view(name, index.pam_path(name), options, input.get(), workspace.get(), &v, f)) return false;
    out->views.push_back(std::move(v));
  }
  if (out->views.empty()) return fail(f, "no_frames", options.corpus + ": no frames of scenario " + spec.scenario);
  for (const LinesView& v : out->views) {
    add_view(v, spec.line_j, &out->groups[group_key(spec, v)]);
    add_view(v, spec.line_j, &out->all);
  }
  return true;
}

}  // namespace eval
}  // namespace turf
