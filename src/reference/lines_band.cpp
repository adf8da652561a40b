// The reference of the wall/line step's kind from the band and of the
// painted pair (docs/lines.md, "Kind", "One reading a painted
// line"), from the same rules in double: the samples and the pixel walk on
// the core's grid (they are decisions), the band's width on the field in
// double against the edge's ground line.
#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/lines.hpp"
#include "turf/field.hpp"

namespace turf {
namespace ref {

namespace {

constexpr double kLineWidthMm = 25.0, kNarrowBandMm = 2 * kLineWidthMm;
constexpr int kSkipField = 2;

bool carpet(const Frame& f, int x, int y) { return (f.c[y][x] & kCdtDarkGreen) != 0; }

// The pixel a coordinate in [-0.5, size - 0.5] lies in (its upper border
// belongs to the next pixel, the last one's to the last).
int pixel_of(double v, int size) { return std::min(static_cast<int>(std::floor(v + 0.5)), size - 1); }

enum class Band { none, narrow, open, other };

struct Walk {
  const Frame& frame;
  const Transform& transform;
  const CameraConstants& camera;
  CameraKind kind;
  double e0x, e0y, dx, dy;  // the edge's ground line, mm
  bool vertical;
  int step;

  bool within(double gx, double gy, double width) const {
    return std::fabs(dx * (gy - e0y) - dy * (gx - e0x)) <= width * std::hypot(dx, dy);
  }

  Band sample(double x, double y, double* margin) const {
    int px = pixel_of(x, kImageWidth), py = pixel_of(y, kImageHeight);
    int& k = vertical ? py : px;
    const int limit = vertical ? kImageHeight : kImageWidth;
    int skipped = 0, run = 0;
    while (k >= 0 && k < limit && carpet(frame, px, py) && skipped < kSkipField) k += step, ++skipped;
    while (k >= 0 && k < limit && !carpet(frame, px, py)) k += step, ++run;
    if (run == 0) return Band::none;
    const bool closed = k >= 0 && k < limit;
    const double end = k - 1.5 * step;  // one pixel short of the carpet (or the border)
    double gx = e0x, gy = e0y;
    const bool near = (end - (vertical ? y : x)) * step <= 0;
    const bool grounded =
        near || ground_point(transform, camera, kind, vertical ? x : end, vertical ? end : y, &gx, &gy) == Status::ok;
    if (grounded && !near) {
      const double width = std::fabs(dx * (gy - e0y) - dy * (gx - e0x)) / std::hypot(dx, dy);
      *margin = std::min(*margin, std::fabs(width - kNarrowBandMm) - (0.5 + 0.5e-3 * std::hypot(gx, gy)));
    }
    if (grounded && within(gx, gy, kNarrowBandMm)) return closed ? Band::narrow : Band::other;
    return closed ? Band::other : Band::open;
  }
};

// floor(a / b) for b > 0.
long floor_div(long a, long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

void classify_band(const Frame& frame, const Transform& transform, const CameraConstants& camera, CameraKind kind,
                   const ObservationD& o, SegmentD* seg) {
  seg->band[0] = seg->band[1] = seg->band[2] = 0;
  seg->band_margin_mm = std::numeric_limits<double>::infinity();
  seg->kind = LineKind::unknown;
  if (o.status != Status::ok) return;
  const double c = kHoughTrig.cos[seg->m], s = kHoughTrig.sin[seg->m];
  const bool vertical = std::fabs(s) >= std::fabs(c);
  const int step = seg->bright * (vertical ? s : c) > 0 ? 1 : -1;
  const Walk walk{frame, transform, camera, kind, o.end_mm[0], o.end_mm[1], o.end_mm[2] - o.end_mm[0],
                  o.end_mm[3] - o.end_mm[1], vertical, step};
  // The samples on the core's 1/256 px grid.
  long p[4];
  for (int i = 0; i < 4; ++i) p[i] = std::lround(o.end_px[i] * 256.0);
  constexpr int kParts = kBandSamples + 1;
  for (int i = 1; i <= kBandSamples; ++i) {
    const Band b = walk.sample(static_cast<double>(floor_div(p[0] * (kParts - i) + p[2] * i, kParts)) / 256.0,
                               static_cast<double>(floor_div(p[1] * (kParts - i) + p[3] * i, kParts)) / 256.0,
                               &seg->band_margin_mm);
    if (b != Band::none) ++seg->band[static_cast<int>(b) - 1];
  }
  if (seg->band[0] >= kBandLine) {
    seg->kind = LineKind::line;
  } else if (seg->band[1] >= kBandWall && seg->band[0] == 0 && o.field_toward_robot) {
    seg->kind = LineKind::wall;
  }
}

PaintedLineD pair_edges(const std::vector<SegmentD>& segments, const std::vector<ObservationD>& observations) {
  PaintedLineD out{false, 0, 0};
  if (segments.size() != 2 || observations.size() != 2) return out;
  for (int i = 0; i < 2; ++i) {
    if (observations[i].status != Status::ok || segments[i].kind != LineKind::line) return out;
  }
  if (observations[0].field_toward_robot == observations[1].field_toward_robot) return out;
  const ObservationD& near = observations[observations[0].field_toward_robot ? 0 : 1];
  const ObservationD& far = observations[observations[0].field_toward_robot ? 1 : 0];
  double dzeta = std::remainder(far.zeta_deg - near.zeta_deg, 360.0);
  if (dzeta <= -180) dzeta += 360;
  const double gap = far.lambda_mm - near.lambda_mm;
  if (std::fabs(dzeta) > 10.0 || gap < 0 || gap > kPairGap / 16.0) return out;
  out = PaintedLineD{true, near.lambda_mm + gap / 2, near.zeta_deg + dzeta / 2};
  return out;
}

}  // namespace ref
}  // namespace turf
