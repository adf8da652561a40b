// Wall, painted line or unknown from the band of non-carpet pixels beyond the
// edge, measured on the field (docs/lines.md, "Kind"): a
// painted line is a white band 25 mm wide with carpet on both sides, a wall
// a white rise with no carpet beyond it.
#include <cstdint>

#include "core/numerics/floor_div.hpp"
#include "turf/field.hpp"
#include "turf/lines.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// What one sample across the edge found.
enum class Band : std::uint8_t {
  none,    // no non-carpet pixel next to the edge there
  narrow,  // carpet again within twice a painted line's width
  open,    // no carpet up to the image border, and already wider than a painted line can be (narrow)
  other,   // anything else: wider with carpet beyond (a robot), or cut by the border too soon to tell
};

constexpr mm_q4 kLineWidth = kPaintedLineWidth >> (kMm16Shift - kMmShift);
constexpr mm_q4 kNarrowBand = 2 * kLineWidth;  // mixed pixels and the camera state's error
constexpr int kSkipField = 2;  // carpet pixels passed over before the band (the fit is within a pixel)

// The pixel an image coordinate within [-0.5, size - 0.5] px lies in (its
// upper border counts for the pixel below it).
int pixel_of(subpx_q8 v, int size) {
  const int k = (v + kSubpxOne / 2) >> kSubpxShift;
  return k < size ? k : size - 1;
}

bool is_field(const FieldMask& field, int x, int y) { return ((field.bits[y][x >> 5] >> (x & 31)) & 1u) != 0; }

// The edge's ground line, E0 + s d, with |d| (all mm_q4).
struct EdgeLine {
  GroundPoint e0;
  std::int32_t dx, dy;
  std::int64_t length;
  // Whether g is within `width` of the line.
  bool within(const GroundPoint& g, mm_q4 width) const {
    const std::int64_t cross =
        std::int64_t{dx} * (std::int64_t{g.y} - e0.y) - std::int64_t{dy} * (std::int64_t{g.x} - e0.x);
    return (cross < 0 ? -cross : cross) <= width * length;
  }
};

struct Sampler {
  const FieldMask& field;
  const CameraTransform& transform;
  const CameraModel& camera;
  const EdgeLine& line;
  bool vertical;  // walk along a column (the edge's normal is nearer the image's y axis)
  int step;       // +1 or -1: toward the edge's bright side

  // The band across the edge at the image point (x, y) (subpx_q8).
  Band sample(subpx_q8 x, subpx_q8 y) const {
    int px = pixel_of(x, kImageWidth), py = pixel_of(y, kImageHeight);  // the pixel the point is in
    int& k = vertical ? py : px;
    const int limit = vertical ? kImageHeight : kImageWidth;
    int skipped = 0, run = 0;
    while (k >= 0 && k < limit && is_field(field, px, py) && skipped < kSkipField) {
      k += step;
      ++skipped;
    }
    while (k >= 0 && k < limit && !is_field(field, px, py)) {
      k += step;
      ++run;
    }
    if (run == 0) return Band::none;
    const bool closed = k >= 0 && k < limit;
    // The band ends at the border of pixel k facing the edge; one pixel less
    // is what it surely covers (its last pixel may be a mixed one).
    const subpx_q8 end = (2 * k - 3 * step) * (kSubpxOne / 2);
    const bool within_a_pixel = (end - (vertical ? y : x)) * step <= 0;
    GroundPoint g = line.e0;
    const bool grounded = within_a_pixel ||
                          ground_point(transform, camera, vertical ? x : end, vertical ? end : y, &g) == Status::ok;
    if (grounded && line.within(g, kNarrowBand)) return closed ? Band::narrow : Band::other;
    return closed ? Band::other : Band::open;
  }
};

// An observation as observe_segment makes one: its endpoints in the image and
// on the field within 8 m (so that no sum or product below overflows).
bool usable_observation(const LineObservation& o) {
  constexpr subpx_q8 kHalf = kSubpxOne / 2;
  constexpr mm_q4 kFar = 8000 * kMmOne;
  for (int i = 0; i < 2; ++i) {
    const subpx_q8 x = o.end_px[2 * i], y = o.end_px[2 * i + 1];
    if (x < -kHalf || x > (kImageWidth - 1) * kSubpxOne + kHalf || y < -kHalf ||
        y > (kImageHeight - 1) * kSubpxOne + kHalf || o.end[i].x < -kFar || o.end[i].x > kFar ||
        o.end[i].y < -kFar || o.end[i].y > kFar) {
      return false;
    }
  }
  return true;
}

}  // namespace

Status classify_band(const FieldMask& field, const CameraTransform& transform, const CameraModel& camera,
                     const LineObservation& observation, LineSegment* segment) noexcept {
  if (segment == nullptr || segment->m < 0 || segment->m >= kHoughAngles ||
      (segment->bright != 1 && segment->bright != -1)) {
    return Status::invalid_argument;
  }
  const subpx_q8* p = observation.end_px;
  if (observation.status == Status::ok && !usable_observation(observation)) return Status::invalid_argument;
  LineSegment& seg = *segment;
  seg.band[0] = seg.band[1] = seg.band[2] = 0;
  seg.kind = LineKind::unknown;
  if (observation.status != Status::ok) return Status::ok;  // no ground line: nothing to measure against
  const GroundPoint e0 = observation.end[0], e1 = observation.end[1];
  const std::int32_t dx = e1.x - e0.x, dy = e1.y - e0.y;  // within 8 m: |d| < 2^18
  const EdgeLine line{e0, dx, dy,
                      isqrt64(static_cast<std::uint64_t>(std::int64_t{dx} * dx + std::int64_t{dy} * dy))};
  const std::int32_t c = kHoughTrig.cos[seg.m], s = kHoughTrig.sin[seg.m];
  const bool vertical = (s < 0 ? -s : s) >= (c < 0 ? -c : c);
  const std::int32_t toward = seg.bright * (vertical ? s : c);
  const Sampler sampler{field, transform, camera, line, vertical, toward > 0 ? 1 : -1};
  // kBandSamples samples, evenly spaced inside the usable part.
  constexpr int kParts = kBandSamples + 1;
  for (int i = 1; i <= kBandSamples; ++i) {
    const Band b = sampler.sample(floor_div(p[0] * (kParts - i) + p[2] * i, kParts),
                                  floor_div(p[1] * (kParts - i) + p[3] * i, kParts));
    if (b == Band::narrow) ++seg.band[0];
    if (b == Band::open) ++seg.band[1];
    if (b == Band::other) ++seg.band[2];
  }
  const int narrow = seg.band[0], open = seg.band[1];
  // Carpet just beyond the edge in two places is a painted line, whatever
  // stands in front of it elsewhere; a far edge (carpet beyond it) is never
  // a wall's.
  if (narrow >= kBandLine) {
    seg.kind = LineKind::line;
  } else if (open >= kBandWall && narrow == 0 && observation.field_toward_robot) {
    seg.kind = LineKind::wall;
  }
  return Status::ok;
}

}  // namespace turf
