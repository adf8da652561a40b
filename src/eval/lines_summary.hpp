// What a group of views of a wall/line experiment measured of line j
// (docs/accuracy.md; host only).
#ifndef TURF_EVAL_LINES_SUMMARY_HPP
#define TURF_EVAL_LINES_SUMMARY_HPP

#include <string>

#include "eval/lines_matching.hpp"
#include "eval/stats.hpp"

namespace turf {
namespace eval {

struct LinesSummary {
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
  // lambda: the centre estimate for a painted line, lambda itself for a wall.
  Stat lambda, lambda_error, centre, centre_error, zeta, zeta_error;
  // Without the acceptance threshold: every kept segment whose nearest truth
  // edge (step 1 of match()) belongs to line j, accepted or not.
  Stat nearest_lambda_error, nearest_zeta_error;
};

// Adds a view's kept segments.
void add_view(const LinesView& v, int j, LinesSummary* s);

Json summary_json(const LinesSummary& s);

// How often field_toward_robot was right for line j's segments, as a sentence.
std::string field_side_summary(const LinesSummary& s);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LINES_SUMMARY_HPP
