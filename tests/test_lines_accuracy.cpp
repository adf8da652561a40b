// Sub-pixel edge points against the truth (spec sec. 2.2 NOTE): on the clean
// corpus (build/corpus-clean: pixels are exact area averages, no noise), the
// distance of every edge point from the true edge it lies on (the side
// file's segment_px), beside the plain centre of its pixel, and the thesis's
// variant (eq. 2.3.2 on the boundary pixel itself).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "eval/lines_matching.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

constexpr const char* kCleanCorpus = "build/corpus-clean";

struct Edge {
  double x0, y0, x1, y1;
};

// The truth's line edges in the image (the side file read as the experiments read it).
std::vector<Edge> truth_edges(const host::Json& side) {
  std::vector<eval::TruthEdge> edges;
  std::string error;
  EXPECT_TRUE(eval::truth_edges(side, &edges, &error)) << error;
  std::vector<Edge> out;
  for (const eval::TruthEdge& e : edges) {
    if (e.which == "centre" || !e.in_image) continue;
    out.push_back(Edge{e.segment_px[0], e.segment_px[1], e.segment_px[2], e.segment_px[3]});
  }
  return out;
}

// Distance from (x, y) to the edge's line, when its foot lies on the
// segment (within 1 px of its ends); else infinity.
double distance(const Edge& e, double x, double y) {
  const double dx = e.x1 - e.x0, dy = e.y1 - e.y0, len = std::hypot(dx, dy);
  if (len < 1e-9) return INFINITY;
  const double along = ((x - e.x0) * dx + (y - e.y0) * dy) / len;
  if (along < -1 || along > len + 1) return INFINITY;
  return std::fabs((x - e.x0) * dy - (y - e.y0) * dx) / len;
}

struct Stats {
  std::vector<double> d;
  double median() const { return d[d.size() / 2]; }
  double q95() const { return d[d.size() * 95 / 100]; }
  double worst() const { return d.back(); }
  void sort() { std::sort(d.begin(), d.end()); }
};

TEST(LinesAccuracy, SubPixelPointsLieOnTheTrueEdges) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(kCleanCorpus, &names, &error)) << error;
  auto file = std::make_unique<testing::CorpusFile>();
  auto field = std::make_unique<FieldMask>();
  auto scratch = std::make_unique<EdgeWorkspace>();
  auto points = std::make_unique<EdgePoints>();
  Stats ours, centre, thesis;
  // Points with no true edge within 1.5 px, in frames with and without a robot in the truth.
  long far[2] = {0, 0}, total[2] = {0, 0};
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(kCleanCorpus, names[i], file.get(), &error)) << error;
    if (file->scenario == "random" || file->scenario == "robot_ahead") continue;  // the line scenes
    const std::vector<Edge> edges = truth_edges(file->side);
    const int with_robots = file->side["truth"]["robots"].empty() ? 0 : 1;
    for (const LineParams* params : {&kDefaultLineParams, &kThesisLineParams}) {
      ASSERT_EQ(make_field_mask(file->frame, field.get()), Status::ok);
      ASSERT_EQ(extract_edge_points(file->frame, *field, *params, scratch.get(), points.get()), Status::ok);
      for (int k = 0; k < points->count; ++k) {
        const EdgePoint& e = points->points[k];
        const double x = e.x / 256.0, y = e.y / 256.0;
        // The true edge this point is on: the nearest, within 1.5 px;
        // farther ones are edges of robots and the like.
        const Edge* best = nullptr;
        double d = 1.5;
        for (const Edge& t : edges) {
          const double dt = distance(t, x, y);
          if (dt < d) {
            d = dt;
            best = &t;
          }
        }
        if (params == &kThesisLineParams) {
          if (best != nullptr) thesis.d.push_back(d);
          continue;
        }
        ++total[with_robots];
        if (best == nullptr) {
          ++far[with_robots];
          continue;
        }
        ours.d.push_back(d);
        centre.d.push_back(std::min(1.5, distance(*best, e.px, e.py)));
      }
    }
  }
  ASSERT_GT(ours.d.size(), 10000u);
  ours.sort();
  centre.sort();
  thesis.sort();
  std::printf("  %zu edge points on true edges; farther than 1.5 px from any: %ld of %ld in frames with robots,\n"
              "  %ld of %ld without: distance from the true edge, px\n"
              "    sub-pixel (mixed pixel)  median %.3f  95%% %.3f  worst %.3f\n"
              "    eq. 2.3.2 on the boundary pixel (thesis)  median %.3f  95%% %.3f  worst %.3f\n"
              "    pixel centre (baseline)  median %.3f  95%% %.3f  worst %.3f\n",
              ours.d.size(), far[1], total[1], far[0], total[0], ours.median(), ours.q95(), ours.worst(), thesis.median(),
              thesis.q95(), thesis.worst(), centre.median(), centre.q95(), centre.worst());
  // docs/lines.md quotes the host's figures over every frame: median 0.019 px,
  // 95 % 0.101 px (the MIPS runs' 1 frame in 10 give the same). The bounds
  // leave about a quarter more.
  EXPECT_LE(ours.median(), 0.025);
  EXPECT_LE(ours.q95(), 0.125);
  // The points off every true edge: in frames with robots, the robots' own
  // edges (24 % of those frames' points); without, 13 of 77,700 points
  // (0.017 %; on MIPS 4 of 8,205), at the top right of three touch frames
  // (pan -30 deg), on something the truth's line edges do not list. A step
  // that put points off the edges would raise both.
  EXPECT_LE(far[0], total[0] / 1000) << "0.1 % of the points in frames without robots";
  EXPECT_LE(far[1], total[1] * 3 / 10) << "30 % of the points in frames with robots";
  EXPECT_LT(ours.median(), centre.median());
  EXPECT_LT(ours.median(), thesis.median());
}

}  // namespace
}  // namespace turf
