// The wall/line experiments' matching rule and statistics (src/eval,
// docs/accuracy.md "How a segment is matched to the truth"), on hand-made
// truths: what a kept segment matches, what a view counts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "eval/lines_matching.hpp"
#include "eval/lines_summary.hpp"

namespace turf {
namespace eval {
namespace {

TruthEdge edge(int j, const char* kind, const char* which, double lambda, double zeta, bool in_image = true,
               double visible = 20) {
  TruthEdge e;
  e.j = j;
  e.kind = kind;
  e.which = which;
  e.lambda_mm = lambda;
  e.zeta_deg = zeta;
  e.in_image = in_image;
  e.visible_px = visible;
  return e;
}

// A painted line j 9 across the image: its near edge on row 40, its far edge on row 30.
std::vector<TruthEdge> penalty_line() {
  std::vector<TruthEdge> edges = {edge(9, "line", "centre", 400, 0), edge(9, "line", "near edge", 387.5, 0),
                                  edge(9, "line", "far edge", 412.5, 0), edge(3, "wall", "base", 900, 0)};
  const double rows[] = {35, 40, 30, 10};
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double r = rows[k];
    edges[k].segment_px[0] = 0, edges[k].segment_px[1] = r, edges[k].segment_px[2] = 87, edges[k].segment_px[3] = r;
  }
  return edges;
}

KeptSegment segment(double lambda, double zeta, double row, bool toward, LineKind kind = LineKind::line) {
  KeptSegment s;
  s.lambda_mm = lambda;
  s.zeta_deg = zeta;
  s.end_px[0] = 5, s.end_px[1] = row, s.end_px[2] = 80, s.end_px[3] = row;
  s.toward = toward;
  s.kind = kind;
  s.reliability = 50;
  return s;
}

TEST(EvalLines, WrapIsHalfOpen) {
  EXPECT_EQ(wrap_deg(180), 180);
  EXPECT_EQ(wrap_deg(-180), 180);
  EXPECT_EQ(wrap_deg(190), -170);
  EXPECT_EQ(wrap_deg(-190), 170);
  EXPECT_EQ(wrap_deg(720 + 10), 10);
}

TEST(EvalLines, TheImageSaysWhichEdgeOfAPaintedLine) {
  const std::vector<TruthEdge> edges = penalty_line();
  // Nearest in (lambda, zeta) is the near edge, but the segment lies on the far edge's row.
  KeptSegment s = segment(390, 1, 30.2, false);
  match(edges, &s);
  ASSERT_TRUE(s.matched);
  EXPECT_EQ(s.lambda_nearest, "near edge");
  EXPECT_EQ(s.truth.which, "far edge");
  EXPECT_EQ(s.centre_truth_mm, 400);
  EXPECT_TRUE(s.toward_right());  // false for a far edge is right
  EXPECT_EQ(s.centre_estimate(), 390 - kHalfLineMm);
  EXPECT_DOUBLE_EQ(s.lambda_error(), 390 - 412.5);
}

TEST(EvalLines, AcceptedBelowTheCostOnly) {
  const std::vector<TruthEdge> edges = penalty_line();
  // |dlambda| / 50 + |dzeta| / 10: 100 / 50 + 9 / 10 = 2.9 matches, 2 + 11 / 10 = 3.1 does not.
  KeptSegment near = segment(900 - 100, 9, 10, true, LineKind::wall);
  match(edges, &near);
  EXPECT_TRUE(near.matched);
  EXPECT_EQ(near.truth.j, 3);
  EXPECT_NEAR(near.cost, 2.9, 1e-12);
  KeptSegment far = segment(900 + 100, -11, 10, true, LineKind::wall);
  match(edges, &far);
  EXPECT_FALSE(far.matched);
  EXPECT_NEAR(far.cost, 3.1, 1e-12);
  EXPECT_TRUE(std::isnan(far.centre_truth_mm));
  // Nothing in the image to match: no candidate at all.
  std::vector<TruthEdge> hidden = edges;
  for (TruthEdge& e : hidden) e.in_image = false;
  KeptSegment none = segment(400, 0, 35, true);
  match(hidden, &none);
  EXPECT_FALSE(none.matched);
  EXPECT_TRUE(std::isinf(none.cost));
}

TEST(EvalLines, AViewCountsWhatItSeesAndHowWell) {
  LinesView v;
  v.edges = penalty_line();
  v.edges[2].visible_px = 5;  // the far edge barely shows: j 9 is still visible by its near edge
  KeptSegment a = segment(386, 0.5, 40, true);                        // j 9's near edge, kind right
  KeptSegment b = segment(880, 2, 10, true, LineKind::line);          // the wall, called a line
  KeptSegment c = segment(100, 80, 20, true, LineKind::unknown);      // nothing
  for (KeptSegment* s : {&a, &b, &c}) {
    match(v.edges, s);
    v.kept.push_back(*s);
  }
  EXPECT_TRUE(v.sees(9));
  EXPECT_TRUE(v.in_view(9));
  EXPECT_TRUE(v.visible(9));
  EXPECT_FALSE(v.sees(1));
  LinesSummary s;
  add_view(v, 9, &s);
  EXPECT_EQ(s.views, 1);
  EXPECT_EQ(s.seen, 1);
  EXPECT_EQ(s.kept, 3);
  EXPECT_EQ(s.matched_j, 1);
  EXPECT_EQ(s.matched_other, 1);
  EXPECT_EQ(s.other_views, 1);
  EXPECT_EQ(s.unmatched, 1);
  EXPECT_EQ(s.kind_right, 1);
  EXPECT_EQ(s.kind_wrong, 1);
  EXPECT_EQ(s.edge_matched[0], 1);
  EXPECT_EQ(s.edge_toward_right[0], 1);
  ASSERT_EQ(s.lambda.n(), 1);
  EXPECT_EQ(s.lambda.mean(), 386 + kHalfLineMm);  // a painted line's lambda is its centre estimate
  EXPECT_DOUBLE_EQ(s.centre_error.mean(), 386 + kHalfLineMm - 400);
  const Json j = summary_json(s);
  EXPECT_EQ(j["matched"], 1);
  EXPECT_EQ(j["kind"]["wrong"], 1);
  EXPECT_EQ(j["lambda_mm"]["n"], 1);
  EXPECT_TRUE(j["lambda_mm"]["sd"].is_null());  // the sd of one is undefined
}

TEST(EvalLines, TruthEdgesComeFromTheSideFileOrAReason) {
  const host::Json side = {
      {"truth",
       {{"lines",
         {{{"j", 9}, {"kind", "line"}, {"edges", {{{"which", "near edge"}, {"lambda_mm", 387.5}, {"zeta_deg", 0},
                                                   {"segment_px", {1, 2, 3, 4}}, {"visible_px", 12}},
                                                  {{"which", "far edge"}, {"lambda_mm", 412.5}, {"zeta_deg", 0},
                                                   {"segment_px", nullptr}, {"visible_px", 0}}}}}}}}}};
  std::vector<TruthEdge> edges;
  std::string error;
  ASSERT_TRUE(truth_edges(side, &edges, &error)) << error;
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_TRUE(edges[0].in_image);
  EXPECT_EQ(edges[0].segment_px[3], 4);
  EXPECT_FALSE(edges[1].in_image);
  EXPECT_TRUE(edges[0].is_candidate());
  host::Json old = side;
  old["truth"]["lines"][0]["edges"][0].erase("visible_px");
  EXPECT_FALSE(truth_edges(old, &edges, &error));
  EXPECT_NE(error.find("visible_px"), std::string::npos);
  EXPECT_FALSE(truth_edges(host::Json::object(), &edges, &error));
  EXPECT_EQ(error, "side file without truth.lines");
}

}  // namespace
}  // namespace eval
}  // namespace turf
