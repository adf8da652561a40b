// The wall/line experiments' matching rule (docs/accuracy.md): the segments
// the core keeps in a rendered frame, each matched to the truth edge of the
// side file it measures (host only).
#ifndef TURF_EVAL_LINES_MATCHING_HPP
#define TURF_EVAL_LINES_MATCHING_HPP

#include <string>
#include <vector>

#include "host/json.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace eval {

// Kept: a segment with this reliability or more and a usable observation.
constexpr int kMinReliability = 10;
// The matching cost |dlambda| / 50 mm + |dzeta| / 10 deg, accepted below 3.
constexpr double kLambdaScaleMm = 50.0, kZetaScaleDeg = 10.0, kAcceptCost = 3.0;
// Half a painted line's width: its centre from an edge's lambda.
constexpr double kHalfLineMm = 12.5;
// A line is visible in a view when an edge of it shows this many pixels.
constexpr double kVisibleMinPx = 10.0;

// d wrapped to (-180, 180].
double wrap_deg(double d);

// One edge of a line of the side file's truth (truth.lines[].edges[]).
struct TruthEdge {
  int j = 0;                 // the thesis's line number, 1..11
  std::string kind, which;   // kind: wall / line; which: centre, near edge, far edge, base
  double lambda_mm = 0, zeta_deg = 0, visible_px = 0;
  bool in_image = false;     // segment_px is not null
  double segment_px[4] = {0, 0, 0, 0};
  bool is_candidate() const;  // what a segment may match: a wall's base, a painted line's edges
};

// Every edge of the truth's lines, or false with a message.
bool truth_edges(const host::Json& side, std::vector<TruthEdge>* out, std::string* error);

// A kept segment and what it matched.
struct KeptSegment {
  double end_px[4] = {0, 0, 0, 0};  // the segment's endpoints in the image
  int reliability = 0;
  LineKind kind = LineKind::unknown;
  double lambda_mm = 0, zeta_deg = 0;
  bool toward = false;  // field_toward_robot
  bool matched = false;
  TruthEdge truth;      // the edge nearest in cost (step 1); matched: for a painted line, the edge the image says (step 2)
  double cost = 0;
  std::string lambda_nearest;  // which edge step 1 chose
  double centre_truth_mm = 0;  // the matched painted line's centre (NaN otherwise)

  // A painted line's centre estimate: lambda + 12.5 mm when field_toward_robot (a near edge), else - 12.5 mm.
  double centre_estimate() const { return toward ? lambda_mm + kHalfLineMm : lambda_mm - kHalfLineMm; }
  // field_toward_robot is right for a near edge or a wall's base when true, for a far edge when false.
  bool toward_right() const { return toward == (truth.which != "far edge"); }
  double lambda_error() const { return lambda_mm - truth.lambda_mm; }
  double zeta_error() const { return wrap_deg(zeta_deg - truth.zeta_deg); }
};

// Step 1: the candidate edge in view nearest in cost names the wall or line;
// accepted when below kAcceptCost. Step 2, painted lines: its two edges lie
// 25 mm apart, within lambda's spread, so which one the segment is comes from
// the image: the edge whose true image line passes nearer to the segment's
// two endpoints (the sum of their distances).
void match(const std::vector<TruthEdge>& edges, KeptSegment* s);

// A frame of a corpus through the core's extract_lines, its kept segments matched.
struct LinesView {
  std::string name;
  host::Json params;                // the scenario's parameters (side file "params")
  std::vector<TruthEdge> edges;     // every edge of the lines in view, centres included
  std::vector<KeptSegment> kept;
  bool sees(int j) const;           // a segment matched to line j
  bool in_view(int j) const;        // an edge of j in the image
  bool visible(int j) const;        // an edge of j with visible_px >= kVisibleMinPx
};

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LINES_MATCHING_HPP
