#include "reference/lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

namespace turf {
namespace ref {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool inside(int x, int y) { return x >= 0 && x < kImageWidth && y >= 0 && y < kImageHeight; }
// Only ever read inside the image (the rules look outside it never); NaN
// would poison any comparison that did.
bool field(const Frame& f, int x, int y) { return inside(x, y) && (f.c[y][x] & kCdtDarkGreen) != 0; }
double lum(const Frame& f, int x, int y) { return inside(x, y) ? f.y[y][x] : std::nan(""); }

// cos and sin of theta_m: the q14 table (what the thesis and the core vote
// with) or libm.
void trig(int m, Flavour flavour, double* c, double* s) {
  if (flavour == Flavour::reference) {
    *c = kHoughTrig.cos[m] / 16384.0;
    *s = kHoughTrig.sin[m] / 16384.0;
  } else {
    *c = std::cos(2.0 * m * kPi / 180.0);
    *s = std::sin(2.0 * m * kPi / 180.0);
  }
}

double round_half_up(double v) { return std::floor(v + 0.5); }

}  // namespace

std::vector<EdgePointD> edge_points(const Frame& f, const LineParams& params, Flavour flavour) {
  std::vector<EdgePointD> out;
  std::set<std::pair<int, int>> taken;  // (pixel, polarity)
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      // Sec. 2.3.1: a dark-green pixel with a 4-neighbour in the image that is not.
      if (!field(f, x, y)) continue;
      bool boundary = false;
      const int nx[4] = {-1, 1, 0, 0}, ny[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        if (inside(x + nx[k], y + ny[k]) && !field(f, x + nx[k], y + ny[k])) boundary = true;
      }
      if (!boundary) continue;
      // The axis the edge crosses: the larger central difference among the
      // axes inside the image whose brighter neighbour is off the field.
      int ax = 0, ay = 0;
      double best = 0;
      for (int k = 0; k < 2; ++k) {
        const int ux = k == 0 ? 1 : 0, uy = k == 0 ? 0 : 1;
        if (!inside(x - ux, y - uy) || !inside(x + ux, y + uy)) continue;
        const double d = lum(f, x + ux, y + uy) - lum(f, x - ux, y - uy);
        const int step = d > 0 ? 1 : -1;
        if (d == 0 || field(f, x + step * ux, y + step * uy) || std::fabs(d) <= best) continue;
        best = std::fabs(d);
        ax = step * ux;
        ay = step * uy;
      }
      if (ax == 0 && ay == 0) continue;
      // The edge pixel (EdgePixelRule::mixed): the bright-side neighbour when
      // it is further from its own bright neighbour than the boundary pixel
      // is from its dark one.
      int cx = x, cy = y;
      if (params.edge_pixel == EdgePixelRule::mixed && inside(x + 2 * ax, y + 2 * ay) &&
          lum(f, x + 2 * ax, y + 2 * ay) - lum(f, x + ax, y + ay) > lum(f, x, y) - lum(f, x - ax, y - ay)) {
        cx = x + ax;
        cy = y + ay;
      }
      const double dark = lum(f, cx - ax, cy - ay), bright = lum(f, cx + ax, cy + ay), centre = lum(f, cx, cy);
      if (bright - dark < params.edge_contrast) continue;
      // Sec. 2.3.3 (1): polarity, neighbours outside the image read as the pixel.
      const auto at = [&](int u, int v) { return inside(u, v) ? lum(f, u, v) : lum(f, x, y); };
      const double gx = at(x + 1, y) - at(x - 1, y), gy = at(x, y + 1) - at(x, y - 1);
      const Polarity polarity = params.polarity == PolarityRule::thesis ? (gx > 0 ? Polarity::right : Polarity::left)
                                : (gy > 0 || (gy == 0 && gx > 0)) ? Polarity::right
                                                                  : Polarity::left;
      if (!taken.insert({cy * kImageWidth + cx, static_cast<int>(polarity)}).second) continue;
      // Eq. 2.3.2-2.3.3 with the offset measured from the dark border: the
      // pixel's dark fraction a, the edge a from that border.
      const double a = std::fmin(1.0, std::fmax(0.0, (bright - centre) / (bright - dark)));
      const double offset = flavour == Flavour::reference ? (round_half_up(16 * a) - 8) / 16 : a - 0.5;
      EdgePointD e{static_cast<double>(cx), static_cast<double>(cy), cx, cy,
                   ax != 0 ? EdgeAxis::horizontal : EdgeAxis::vertical, ax + ay, polarity};
      e.x += ax * offset;
      e.y += ay * offset;
      out.push_back(e);
    }
  }
  return out;
}

std::vector<EdgePointD> from_core(const EdgePoints& points) {
  std::vector<EdgePointD> out;
  for (int i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    out.push_back(EdgePointD{e.x / 256.0, e.y / 256.0, e.px, e.py, e.axis, e.bright, e.polarity});
  }
  return out;
}

Hough hough(const std::vector<EdgePointD>& points, Flavour flavour) {
  Hough h;
  for (auto& cells : h.cells) cells.assign(kHoughAngles * kHoughRhoCells, 0);
  for (const EdgePointD& e : points) {
    for (int m = 0; m < kHoughAngles; ++m) {
      double c = 0, s = 0;
      trig(m, flavour, &c, &s);
      const int rho = static_cast<int>(round_half_up(e.x * c + e.y * s));  // (2.3.4), rounded
      if (rho < kHoughRhoMin || rho > kHoughRhoMax) continue;  // only the ideal flavour could
      ++h.cells[static_cast<int>(e.polarity)][m * kHoughRhoCells + rho - kHoughRhoMin];
    }
  }
  for (int p = 0; p < kPolarities; ++p) {
    h.peaks[p] = HoughPeak{0, 0, 0};
    for (int i = 0; i < kHoughAngles * kHoughRhoCells; ++i) {  // raster order: the first maximum
      if (h.cells[p][i] > h.peaks[p].votes) {
        h.peaks[p] = HoughPeak{h.cells[p][i], i / kHoughRhoCells, i % kHoughRhoCells + kHoughRhoMin};
      }
    }
  }
  return h;
}

namespace {

// The voting groups of lines.hpp as [first, last] rows: 0; 1-4, ..., 41-44;
// 45; 46-49, ..., 86-89.
std::vector<std::pair<int, int>> voting_groups() {
  std::vector<std::pair<int, int>> groups{{0, 0}, {kHoughAngles / 2, kHoughAngles / 2}};
  for (int m = 1; m < kHoughAngles / 2; m += kHoughPairsPerPass) {
    groups.emplace_back(m, m + kHoughPairsPerPass - 1);
    groups.emplace_back(kHoughAngles - m - kHoughPairsPerPass + 1, kHoughAngles - m);
  }
  return groups;
}

int cyclic_distance(int a, int b) {
  const int d = std::abs(a - b) % kHoughAngles;
  return std::min(d, kHoughAngles - d);
}

int sobel_row(const Frame& f, int x, int y, Flavour flavour) {
  const auto at = [&f](int u, int v) {
    return static_cast<double>(f.y[std::clamp(v, 0, kImageHeight - 1)][std::clamp(u, 0, kImageWidth - 1)]);
  };
  const double gx = at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1) - at(x - 1, y - 1) - 2 * at(x - 1, y) -
                    at(x - 1, y + 1);
  const double gy = at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1) - at(x - 1, y - 1) - 2 * at(x, y - 1) -
                    at(x + 1, y - 1);
  if (gx == 0 && gy == 0) return kHoughAngles;
  int row = 0;
  double top = -1;
  for (int m = 0; m < kHoughAngles; ++m) {
    double c = 0, s = 0;
    trig(m, flavour, &c, &s);
    const double d = std::fabs(gx * c + gy * s);
    if (d > top) top = d, row = m;
  }
  return row;
}

// The first largest cell of the rows `rows` of one accumulator, in (m, rho) order.
HoughPeak first_largest(const std::vector<int>& cells, const std::vector<bool>& rows) {
  HoughPeak peak{0, 0, 0};
  for (int i = 0; i < kHoughAngles * kHoughRhoCells; ++i) {
    if (rows[static_cast<std::size_t>(i / kHoughRhoCells)] && cells[static_cast<std::size_t>(i)] > peak.votes) {
      peak = HoughPeak{cells[static_cast<std::size_t>(i)], i / kHoughRhoCells, i % kHoughRhoCells + kHoughRhoMin};
    }
  }
  return peak;
}

}  // namespace

WindowedHough hough_windowed(const Frame& frame, const std::vector<EdgePointD>& points, Flavour flavour) {
  WindowedHough h;
  const std::vector<std::pair<int, int>> groups = voting_groups();
  // The cell of a point's vote at row m; -1 off the accumulator (only the
  // ideal flavour could, as hough's).
  const auto cell_of = [flavour](const EdgePointD& e, int m) {
    double c = 0, s = 0;
    trig(m, flavour, &c, &s);
    const int rho = static_cast<int>(round_half_up(e.x * c + e.y * s));
    return rho < kHoughRhoMin || rho > kHoughRhoMax ? -1 : m * kHoughRhoCells + rho - kHoughRhoMin;
  };
  const auto vote = [&h, &cell_of](int p, const EdgePointD& e, int m) {
    const int cell = cell_of(e, m);
    if (cell >= 0) ++h.hough.cells[p][static_cast<std::size_t>(cell)];
  };
  for (int p = 0; p < kPolarities; ++p) {
    h.hough.cells[p].assign(kHoughAngles * kHoughRhoCells, 0);
    h.voted[p].assign(kHoughAngles, false);
  }
  for (const EdgePointD& e : points) {
    const int g = sobel_row(frame, e.px, e.py, flavour);
    h.gradient_row.push_back(g);
    const int p = static_cast<int>(e.polarity);
    for (const auto& [r0, r1] : groups) {
      bool near = g == kHoughAngles;
      for (int m = r0; m <= r1; ++m) near = near || cyclic_distance(m, g) <= kHoughWindowRows;
      for (int m = r0; near && m <= r1; ++m) {
        vote(p, e, m);
        h.voted[p][static_cast<std::size_t>(m)] = true;
      }
    }
  }
  for (int p = 0; p < kPolarities; ++p) {
    h.windowed[p] = first_largest(h.hough.cells[p], h.voted[p]);
    h.hough.peaks[p] = h.windowed[p];
    if (h.windowed[p].votes == 0) continue;
    std::vector<bool> refined(kHoughAngles, false);
    for (int d = -kHoughRefineRows; d <= kHoughRefineRows; ++d) {
      const int m = (h.windowed[p].m + d + kHoughAngles) % kHoughAngles;
      refined[static_cast<std::size_t>(m)] = true;
      for (int r = 0; r < kHoughRhoCells; ++r) h.hough.cells[p][static_cast<std::size_t>(m * kHoughRhoCells + r)] = 0;
      for (const EdgePointD& e : points) {
        if (static_cast<int>(e.polarity) == p) vote(p, e, m);
      }
    }
    h.hough.peaks[p] = first_largest(h.hough.cells[p], refined);
  }
  return h;
}

Status segment(const std::vector<EdgePointD>& points, Polarity polarity, const HoughPeak& peak,
               const LineParams& params, Flavour flavour, SegmentD* out) {
  if (peak.votes <= 0) return Status::no_segment;
  double c = 0, s = 0;
  trig(peak.m, flavour, &c, &s);
  const double near = params.near_distance_q4 / 16.0;
  SegmentD seg{polarity, peak.m, peak.rho, peak.votes, 0, -1, -1, 0, 0, 0, 0, 1, LineKind::unknown, {0, 0}, {0, 0, 0},
               0};
  double t_min = 0, t_max = 0;
  int bright = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const EdgePointD& e = points[i];
    if (e.polarity != polarity || std::fabs(e.x * c + e.y * s - peak.rho) > near) continue;
    const double t = -e.x * s + e.y * c;  // along the line
    if (seg.reliability == 0 || t < t_min) {
      t_min = t;
      seg.first = static_cast<int>(i);
    }
    if (seg.reliability == 0 || t > t_max) {
      t_max = t;
      seg.last = static_cast<int>(i);
    }
    const double toward = e.bright * (e.axis == EdgeAxis::horizontal ? c : s);
    bright += toward > 0 ? 1 : toward < 0 ? -1 : 0;
    ++seg.reliability;
  }
  if (seg.reliability < params.min_reliability) return Status::no_segment;
  seg.x0 = points[seg.first].x;
  seg.y0 = points[seg.first].y;
  seg.x1 = points[seg.last].x;
  seg.y1 = points[seg.last].y;
  seg.bright = bright >= 0 ? 1 : -1;
  *out = seg;
  return Status::ok;
}

void classify(const Frame& f, const LineParams& params, Flavour flavour, SegmentD* seg) {
  double c = 0, s = 0;
  trig(seg->m, flavour, &c, &s);
  seg->field_pixels[0] = seg->field_pixels[1] = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const double side = x * c + y * s - seg->rho;
      if (field(f, x, y) && side != 0) ++seg->field_pixels[side > 0 ? 1 : 0];
    }
  }
  const int fewer = std::min(seg->field_pixels[0], seg->field_pixels[1]);
  seg->kind = fewer < params.wall_field_pixels   ? LineKind::wall
              : fewer >= params.line_field_pixels ? LineKind::line
                                                  : LineKind::unknown;
}

namespace {

struct Ground {
  const Transform& t;
  const CameraConstants& camera;
  CameraKind kind;
  double range_mm;

  Status meet(double x, double y, double* gx, double* gy) const {
    const Status s = ground_point(t, camera, kind, x, y, gx, gy);
    if (s == Status::overflow) return Status::out_of_range;
    if (s != Status::ok) return s;
    return std::hypot(*gx, *gy) > range_mm ? Status::out_of_range : Status::ok;
  }
};

}  // namespace

ObservationD observe(const SegmentD& seg, const Transform& transform, const CameraConstants& camera, CameraKind kind,
                     const LineParams& params, Flavour flavour) {
  const Ground ground{transform, camera, kind, params.max_range / 16.0};
  ObservationD o{Status::ok, {false, false}, {seg.x0, seg.y0, seg.x1, seg.y1}, {0, 0, 0, 0}, 0, 0, true};
  Status met[2];
  for (int i = 0; i < 2; ++i) met[i] = ground.meet(o.end_px[2 * i], o.end_px[2 * i + 1], &o.end_mm[2 * i], &o.end_mm[2 * i + 1]);
  if (met[0] == Status::camera_below_ground) {
    o.status = met[0];
    return o;
  }
  if (met[0] != Status::ok && met[1] != Status::ok) {
    o.status = met[0] == Status::out_of_range || met[1] == Status::out_of_range ? Status::out_of_range
                                                                                : Status::behind_camera;
    return o;
  }
  for (int i = 0; i < 2; ++i) {
    if (met[i] == Status::ok) continue;
    // The last point of the segment, from the good end, that meets the field.
    const int g = 1 - i;
    double lo = 0, hi = 1;
    for (int k = 0; k < 40; ++k) {
      const double t = (lo + hi) / 2;
      const double x = o.end_px[2 * g] + t * (o.end_px[2 * i] - o.end_px[2 * g]);
      const double y = o.end_px[2 * g + 1] + t * (o.end_px[2 * i + 1] - o.end_px[2 * g + 1]);
      double gx = 0, gy = 0;
      (ground.meet(x, y, &gx, &gy) == Status::ok ? lo : hi) = t;
    }
    const double x = o.end_px[2 * g] + lo * (o.end_px[2 * i] - o.end_px[2 * g]);
    const double y = o.end_px[2 * g + 1] + lo * (o.end_px[2 * i + 1] - o.end_px[2 * g + 1]);
    o.end_px[2 * i] = x;
    o.end_px[2 * i + 1] = y;
    (void)ground.meet(x, y, &o.end_mm[2 * i], &o.end_mm[2 * i + 1]);
    o.clipped[i] = true;
  }
  // Sec. 4.3.1: the foot F of the perpendicular from the robot to the line
  // through the two ground points; lambda = |F| (4.3.9), zeta = atan2(-F_x, F_y) (4.3.10).
  const double x0 = o.end_mm[0], y0 = o.end_mm[1], dx = o.end_mm[2] - x0, dy = o.end_mm[3] - y0;
  const double len2 = dx * dx + dy * dy;
  if (len2 == 0 || std::sqrt(len2) < params.min_length / 16.0) {
    o.status = len2 == 0 ? Status::degenerate_segment : Status::too_short;
    return o;
  }
  const double t = -(x0 * dx + y0 * dy) / len2;
  const double fx = x0 + t * dx, fy = y0 + t * dy;
  o.lambda_mm = std::hypot(fx, fy);
  // For lambda = 0 the thesis takes r > 0: the limit of a line just off the
  // origin on the side G0 x d > 0, whose foot points along (d_y, -d_x).
  o.zeta_deg = (o.lambda_mm > 0 ? std::atan2(-fx, fy) : std::atan2(-dy, -dx)) * 180.0 / kPi;
  // Which side of the ground line the field is on: an image point 2 px off
  // the segment's middle on the field side (else on the bright side).
  double c = 0, s = 0;
  trig(seg.m, flavour, &c, &s);
  const double mx = (o.end_px[0] + o.end_px[2]) / 2, my = (o.end_px[1] + o.end_px[3]) / 2;
  const auto side = [&](double px, double py) { return dx * (py - y0) - dy * (px - x0); };
  const double robot = side(0, 0);
  for (int toward_bright = -1; toward_bright <= 1; toward_bright += 2) {
    double gx = 0, gy = 0;
    const double k = 2.0 * toward_bright * seg.bright;
    if (ground.meet(mx + k * c, my + k * s, &gx, &gy) != Status::ok) continue;
    const double field_side = side(gx, gy) * -toward_bright;
    o.field_toward_robot = robot == 0 || (field_side > 0) == (robot > 0);
    break;
  }
  return o;
}

LinesD extract_lines(const Frame& frame, const Transform& transform, const CameraConstants& camera, CameraKind kind,
                     const LineParams& params, Flavour flavour) {
  LinesD out;
  out.points = edge_points(frame, params, flavour);
  if (out.points.size() > static_cast<std::size_t>(kMaxEdgePoints)) {  // not measured (lines.hpp)
    for (HoughPeak& p : out.hough.peaks) p = HoughPeak{0, 0, 0};
    out.painted = pair_edges(out.segments, out.observations);
    return out;
  }
  out.hough = params.hough == HoughRule::windowed ? hough_windowed(frame, out.points, flavour).hough
                                                  : hough(out.points, flavour);
  for (int p = 0; p < kPolarities; ++p) {
    SegmentD seg{};
    if (segment(out.points, static_cast<Polarity>(p), out.hough.peaks[p], params, flavour, &seg) != Status::ok) {
      continue;
    }
    const ObservationD o = observe(seg, transform, camera, kind, params, flavour);
    if (params.kind_rule == KindRule::thesis) {
      classify(frame, params, flavour, &seg);
    } else {
      classify_band(frame, transform, camera, kind, o, &seg);
    }
    out.segments.push_back(seg);
    out.observations.push_back(o);
  }
  out.painted = pair_edges(out.segments, out.observations);
  return out;
}

}  // namespace ref
}  // namespace turf
