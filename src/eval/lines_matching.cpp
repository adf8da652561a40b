#include "eval/lines_matching.hpp"

#include <cmath>

#include "eval/stats.hpp"

namespace turf {
namespace eval {

using host::Json;

double wrap_deg(double d) {
  double w = std::fmod(d + 180.0, 360.0);
  if (w <= 0) w += 360.0;
  return w - 180.0;
}

bool TruthEdge::is_candidate() const {
  return in_image && (kind == "wall" ? which == "base" : (which == "near edge" || which == "far edge"));
}

namespace {

bool string_member(const Json& o, const char* key, std::string* out) {
  const Json* v = host::member(o, key);
  if (v == nullptr || !v->is_string()) return false;
  *out = v->get<std::string>();
  return true;
}

bool read_edge(const Json& e, TruthEdge* r, std::string* error) {
  if (!string_member(e, "which", &r->which) || !host::number_member(e, "lambda_mm", &r->lambda_mm) ||
      !host::number_member(e, "zeta_deg", &r->zeta_deg)) {
    *error = "truth edge without which, lambda_mm or zeta_deg";
    return false;
  }
  if (!host::number_member(e, "visible_px", &r->visible_px)) {
    *error = "truth edge without visible_px (a corpus rendered before it existed: make corpus)";
    return false;
  }
  const Json* seg = host::member(e, "segment_px");
  r->in_image = seg != nullptr && seg->is_array() && seg->size() == 4;
  for (std::size_t k = 0; r->in_image && k < 4; ++k) {
    r->in_image = (*seg)[k].is_number();
    if (r->in_image) r->segment_px[k] = (*seg)[k].get<double>();
  }
  return true;
}

// Distance (px) of the image point (x, y) from the line through segment s.
double distance_to_line(const double (&s)[4], double x, double y) {
  const double dx = s[2] - s[0], dy = s[3] - s[1], len = std::hypot(dx, dy);
  if (len == 0) return std::hypot(x - s[0], y - s[1]);
  return std::fabs((x - s[0]) * dy - (y - s[1]) * dx) / len;
}

// Step 2 of match(): which edge of painted line j the segment is.
void choose_edge(const std::vector<TruthEdge>& edges, KeptSegment* s) {
  const int j = s->truth.j;
  double best = kInf;
  for (const TruthEdge& e : edges) {
    if (e.j != j) continue;
    if (e.which == "centre") s->centre_truth_mm = e.lambda_mm;
    if (!e.in_image || (e.which != "near edge" && e.which != "far edge")) continue;
    const double d = distance_to_line(e.segment_px, s->end_px[0], s->end_px[1]) +
                     distance_to_line(e.segment_px, s->end_px[2], s->end_px[3]);
    if (d < best) {
      best = d;
      s->truth = e;
    }
  }
}

}  // namespace

bool truth_edges(const Json& side, std::vector<TruthEdge>* out, std::string* error) {
  const Json* truth = host::member(side, "truth");
  const Json* lines = truth != nullptr ? host::member(*truth, "lines") : nullptr;
  if (lines == nullptr || !lines->is_array()) {
    *error = "side file without truth.lines";
    return false;
  }
  for (const Json& l : *lines) {
    double j = 0;
    std::string kind;
    const Json* edges = host::member(l, "edges");
    if (!host::number_member(l, "j", &j) || !string_member(l, "kind", &kind) || edges == nullptr ||
        !edges->is_array()) {
      *error = "truth line without j, kind or edges";
      return false;
    }
    for (const Json& e : *edges) {
      TruthEdge r;
      r.j = static_cast<int>(j);
      r.kind = kind;
      if (!read_edge(e, &r, error)) return false;
      out->push_back(r);
    }
  }
  return true;
}

void match(const std::vector<TruthEdge>& edges, KeptSegment* s) {
  s->matched = false;
  s->cost = kInf;
  s->centre_truth_mm = kNaN;
  for (const TruthEdge& e : edges) {
    if (!e.is_candidate()) continue;
    const double cost = std::fabs(s->lambda_mm - e.lambda_mm) / kLambdaScaleMm +
                        std::fabs(wrap_deg(s->zeta_deg - e.zeta_deg)) / kZetaScaleDeg;
    if (cost < s->cost) {
      s->cost = cost;
      s->truth = e;
    }
  }
  s->matched = s->cost < kAcceptCost;
  s->lambda_nearest = s->truth.which;
  if (s->matched && s->truth.kind == "line") choose_edge(edges, s);
}

bool LinesView::sees(int j) const {
  for (const KeptSegment& s : kept) {
    if (s.matched && s.truth.j == j) return true;
  }
  return false;
}

bool LinesView::in_view(int j) const {
  for (const TruthEdge& e : edges) {
    if (e.j == j && e.which != "centre" && e.in_image) return true;
  }
  return false;
}

bool LinesView::visible(int j) const {
  for (const TruthEdge& e : edges) {
    if (e.j == j && e.which != "centre" && e.in_image && e.visible_px >= kVisibleMinPx) return true;
  }
  return false;
}

}  // namespace eval
}  // namespace turf
