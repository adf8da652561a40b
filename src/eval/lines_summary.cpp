#include "eval/lines_summary.hpp"

#include <cmath>

#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

// The kind the step said against the truth's.
void add_kind(const KeptSegment& k, LinesSummary* s) {
  const LineKind truth_kind = k.truth.kind == "wall" ? LineKind::wall : LineKind::line;
  if (k.kind == LineKind::unknown) {
    ++s->kind_unknown;
  } else if (k.kind == truth_kind) {
    ++s->kind_right;
  } else {
    ++s->kind_wrong;
  }
}

// A segment matched to line j itself.
void add_matched_j(const KeptSegment& k, LinesSummary* s) {
  ++s->matched_j;
  const int far = k.truth.which == "far edge" ? 1 : 0;
  ++s->edge_matched[far];
  s->edge_toward_right[far] += k.toward_right() ? 1 : 0;
  const int lambda_far = k.lambda_nearest == "far edge" ? 1 : 0;
  ++s->lambda_edge_matched[lambda_far];
  s->lambda_edge_toward_right[lambda_far] += k.toward == (lambda_far == 0) ? 1 : 0;
  s->lambda_error.add(k.lambda_error());
  s->zeta.add(k.zeta_deg);
  s->zeta_error.add(k.zeta_error());
  if (k.truth.kind == "line") {
    s->centre.add(k.centre_estimate());
    s->centre_error.add(k.centre_estimate() - k.centre_truth_mm);
    s->lambda.add(k.centre_estimate());
  } else {
    s->lambda.add(k.lambda_mm);
  }
}

Json right_of(int right, int checked) { return Json{{"right", right}, {"checked", checked}}; }

}  // namespace

void add_view(const LinesView& v, int j, LinesSummary* s) {
  ++s->views;
  s->in_view += v.in_view(j) ? 1 : 0;
  s->visible += v.visible(j) ? 1 : 0;
  s->seen += v.sees(j) ? 1 : 0;
  s->seen_hidden += v.sees(j) && !v.visible(j) ? 1 : 0;
  bool other = false;
  for (const KeptSegment& k : v.kept) {
    ++s->kept;
    if (std::isfinite(k.cost) && k.truth.j == j) {
      s->nearest_lambda_error.add(k.lambda_error());
      s->nearest_zeta_error.add(k.zeta_error());
    }
    if (!k.matched) {
      ++s->unmatched;
      continue;
    }
    ++s->toward_checked;
    s->toward_right += k.toward_right() ? 1 : 0;
    add_kind(k, s);
    if (k.truth.j != j) {
      ++s->matched_other;
      other = true;
      continue;
    }
    add_matched_j(k, s);
  }
  s->other_views += other ? 1 : 0;
}

Json summary_json(const LinesSummary& s) {
  return Json{{"views", s.views},
              {"in_view", s.in_view},
              {"visible", s.visible},
              {"seen", s.seen},
              {"seen_while_hidden", s.seen_hidden},
              {"kept_segments", s.kept},
              {"matched", s.matched_j},
              {"matched_other_lines", s.matched_other},
              {"views_with_other_lines", s.other_views},
              {"unmatched", s.unmatched},
              {"lambda_mm", stat_json(s.lambda)},
              {"lambda_error_mm", stat_json(s.lambda_error)},
              {"centre_error_mm", stat_json(s.centre_error)},
              {"zeta_deg", stat_json(s.zeta)},
              {"zeta_error_deg", stat_json(s.zeta_error)},
              {"nearest_lambda_error_mm", stat_json(s.nearest_lambda_error)},
              {"nearest_zeta_error_deg", stat_json(s.nearest_zeta_error)},
              {"field_toward_robot",
               {{"right", s.toward_right},
                {"checked", s.toward_checked},
                {"line_near_or_base", right_of(s.edge_toward_right[0], s.edge_matched[0])},
                {"line_far", right_of(s.edge_toward_right[1], s.edge_matched[1])},
                {"line_edge_by_lambda_alone",
                 {{"near_right", s.lambda_edge_toward_right[0]},
                  {"near_checked", s.lambda_edge_matched[0]},
                  {"far_right", s.lambda_edge_toward_right[1]},
                  {"far_checked", s.lambda_edge_matched[1]}}}}},
              {"kind", {{"right", s.kind_right}, {"wrong", s.kind_wrong}, {"unknown", s.kind_unknown}}}};
}

std::string field_side_summary(const LinesSummary& s) {
  return "field_toward_robot of the j 9 segments: right for " + cell(s.edge_toward_right[0]) + " of " +
         cell(s.edge_matched[0]) + " near edges and " + cell(s.edge_toward_right[1]) + " of " +
         cell(s.edge_matched[1]) + " far edges (" +
         percent(s.edge_toward_right[0] + s.edge_toward_right[1], s.matched_j) + "; " +
         percent(s.lambda_edge_toward_right[0] + s.lambda_edge_toward_right[1], s.matched_j) +
         " against the edge nearest in (lambda, zeta) alone); of all matched segments " + cell(s.toward_right) + "/" +
         cell(s.toward_checked) + " (" + percent(s.toward_right, s.toward_checked) + ").";
}

}  // namespace eval
}  // namespace turf
