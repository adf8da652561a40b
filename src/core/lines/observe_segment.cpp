// A segment's endpoints to the field (thesis sec. 3.5) and the line through
// them as (lambda, zeta) (sec. 4.3.1, eq. 4.3.9-4.3.10).
#include <cstdint>

#include "core/camera/ground_kernel.hpp"
#include "turf/lines.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// Field points in 1/256 mm: a short segment's direction needs more than
// mm_q4 (docs/lines.md, "Observation").
constexpr int kFineShift = 8;
struct Fine {
  std::int32_t x, y;
};

std::uint64_t square(std::int32_t v) {
  const std::uint64_t a = abs_u32(v);
  return a * a;
}

struct Ground {
  const CameraTransform& transform;
  const CameraModel& camera;
  std::uint64_t range2;  // max_range^2 in (1/256 mm)^2

  // ok, or why the image point (x, y) in 1/65536 px does not meet the field
  // within the range.
  Status meet(std::int32_t x, std::int32_t y, Fine* g) const {
    const Status s = ground::field_point(transform, camera, x, y, kFineShift, &g->x, &g->y);
    if (s == Status::overflow) return Status::out_of_range;  // beyond 8 km
    if (s != Status::ok) return s;
    return square(g->x) + square(g->y) > range2 ? Status::out_of_range : Status::ok;  // each < 2^62
  }
};

// Image points in 1/65536 px.
constexpr int kUp = ground::kFinePixelShift - kSubpxShift;
struct Pixel {
  std::int32_t x, y;
};
Pixel fine_pixel(subpx_q8 x, subpx_q8 y) { return Pixel{x * (1 << kUp), y * (1 << kUp)}; }

// Moves the failing endpoint `bad` toward the good one to the last point of
// the segment that meets the field, to 1/65536 px, by bisection (the part
// that meets it is one interval: the field in front of the lens is a
// half-plane of the image, the range nearly one). Midpoints of the q16
// coordinates stay within 2^-16 px of the segment.
void clip(const Ground& ground, Pixel good, Pixel bad, Pixel* at, Fine* g) {
  (void)ground.meet(good.x, good.y, g);
  Fine mid_point{0, 0};
  for (;;) {
    const std::int32_t dx = bad.x - good.x, dy = bad.y - good.y;
    if (dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1) break;
    // Coordinates within [-2^15, 2^22.5): the sum does not overflow.
    const Pixel mid{(good.x + bad.x) >> 1, (good.y + bad.y) >> 1};
    if (ground.meet(mid.x, mid.y, &mid_point) == Status::ok) {
      good = mid;
      *g = mid_point;
    } else {
      bad = mid;
    }
  }
  *at = good;
}

// The sign of the cross product (b - a) x (p - a), 64-bit exact (within 8 m:
// each factor < 2^23).
int side(const Fine& a, const Fine& b, std::int64_t px, std::int64_t py) {
  const std::int64_t v = (std::int64_t{b.x} - a.x) * (py - a.y) - (std::int64_t{b.y} - a.y) * (px - a.x);
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

// Whether the field side of the edge is the robot's side of its ground line:
// an image point 2 px off the segment's middle on the field side (or, if
// that does not meet the field, on the bright side) taken to the field.
bool field_toward_robot(const Ground& ground, const LineSegment& seg, const LineObservation& o, const Fine (&end)[2]) {
  const Pixel m0 = fine_pixel(o.end_px[0], o.end_px[1]), m1 = fine_pixel(o.end_px[2], o.end_px[3]);
  const std::int32_t mx = (m0.x + m1.x) >> 1, my = (m0.y + m1.y) >> 1;
  // 2 px along the line's normal (cos, sin) in q14, in 1/65536 px.
  const std::int32_t nx = kHoughTrig.cos[seg.m] * 8, ny = kHoughTrig.sin[seg.m] * 8;
  const int robot = side(end[0], end[1], 0, 0);
  for (int toward_bright = -1; toward_bright <= 1; toward_bright += 2) {
    const int k = toward_bright * seg.bright;
    Fine probe{0, 0};
    if (ground.meet(mx + k * nx, my + k * ny, &probe) != Status::ok) continue;
    const int field = side(end[0], end[1], probe.x, probe.y) * -toward_bright;
    return field == robot || robot == 0;
  }
  return true;  // neither probe meets the field: the usual case, a wall's foot or a near edge
}

// The observation of a segment whose endpoints are in the image: end_px,
// clipped, lambda, zeta and the field side into *o, the ground points into
// end (1/256 mm); its status.
Status measure(const LineSegment& seg, const Ground& ground, mm_q4 min_length, LineObservation* o, Fine (&end)[2]) {
  const subpx_q8 xs[2] = {seg.x0, seg.x1}, ys[2] = {seg.y0, seg.y1};
  Status met[2];
  Pixel px[2];
  for (int i = 0; i < 2; ++i) {
    o->end_px[2 * i] = xs[i];
    o->end_px[2 * i + 1] = ys[i];
    px[i] = fine_pixel(xs[i], ys[i]);
    met[i] = ground.meet(px[i].x, px[i].y, &end[i]);
  }
  if (met[0] == Status::camera_below_ground) return met[0];
  if (met[0] != Status::ok && met[1] != Status::ok) {
    // Both ends off the field: the whole segment is (see clip()).
    return met[0] == Status::out_of_range || met[1] == Status::out_of_range ? Status::out_of_range
                                                                            : Status::behind_camera;
  }
  for (int i = 0; i < 2; ++i) {
    if (met[i] == Status::ok) continue;
    Pixel at{0, 0};
    clip(ground, px[1 - i], px[i], &at, &end[i]);
    o->end_px[2 * i] = round_shift32(at.x, kUp);
    o->end_px[2 * i + 1] = round_shift32(at.y, kUp);
    o->clipped[i] = true;
  }
  // The line through the two ground points G0 + s d (1/256 mm; both within
  // 8 m, so |G0| < 2^21 and |d| < 2^22). The foot of the perpendicular from
  // the origin is F = (G0 x d) N / |d|^2 with N = (d_y, -d_x), so lambda =
  // |G0 x d| / |d| and zeta = atan2(-F_x, F_y) = atan2(-k d_y, -k d_x), k the
  // sign of G0 x d (the limit k > 0 when the line passes through the
  // origin, thesis sec. 4.3.1).
  const Fine& g0 = end[0];
  const std::int32_t dx = end[1].x - g0.x, dy = end[1].y - g0.y;
  if (dx == 0 && dy == 0) return Status::degenerate_segment;
  const std::int64_t cross = std::int64_t{g0.x} * dy - std::int64_t{g0.y} * dx;  // |.| < 2^44
  // lambda in mm_q4 = |cross| / (16 |d|) = 16 |cross| / (256 |d|), with
  // 256 |d| < 2^30 from isqrt64(|d|^2 2^16 < 2^60).
  const std::uint32_t length = isqrt64((square(dx) + square(dy)) << 16);
  // |d| in 1/65536 mm against min_length (<= 1000 mm: below 2^32).
  if (length < static_cast<std::uint32_t>(min_length) << (16 - kMmShift)) return Status::too_short;
  const std::int64_t magnitude = cross < 0 ? -cross : cross;
  std::int32_t lambda = 0;
  if (div64_round(magnitude * 16, static_cast<std::int32_t>(length), &lambda) != Status::ok) {
    return Status::out_of_range;  // cannot happen within 8 m
  }
  const std::int32_t k = cross < 0 ? -1 : 1;
  Angle zeta{0};
  (void)atan2_angle(-k * dy, -k * dx, &zeta);  // (dx, dy) != (0, 0)
  o->lambda = lambda;
  o->zeta = zeta;
  o->field_toward_robot = field_toward_robot(ground, seg, *o, end);
  return Status::ok;
}

}  // namespace

Status observe_segment(const LineSegment& seg, const CameraTransform& transform, const CameraModel& camera,
                       const LineParams& params, LineObservation* out) noexcept {
  if (out == nullptr || check_line_params(params) != Status::ok || seg.m < 0 ||
      seg.m >= kHoughAngles || (seg.bright != 1 && seg.bright != -1)) {
    return Status::invalid_argument;
  }
  const subpx_q8 half = kSubpxOne / 2;
  const subpx_q8 xs[2] = {seg.x0, seg.x1}, ys[2] = {seg.y0, seg.y1};
  for (int i = 0; i < 2; ++i) {
    if (xs[i] < -half || xs[i] > (camera.width - 1) * kSubpxOne + half || ys[i] < -half ||
        ys[i] > (camera.height - 1) * kSubpxOne + half) {
      return Status::invalid_argument;
    }
  }
  const std::int32_t range = params.max_range << (kFineShift - kMmShift);
  const Ground ground{transform, camera, square(range)};
  LineObservation o{};
  Fine end[2] = {{0, 0}, {0, 0}};
  o.status = measure(seg, ground, params.min_length, &o, end);
  for (int i = 0; i < 2; ++i) {
    o.end[i] = GroundPoint{round_shift32(end[i].x, kFineShift - kMmShift),
                           round_shift32(end[i].y, kFineShift - kMmShift)};
  }
  *out = o;
  return o.status;
}

}  // namespace turf
