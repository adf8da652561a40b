// docs/landmarks.md, "Pairs", "Moments", "Usable": a pink blob and the blob
// of another pillar colour stacked with it along the image's vertical, the
// pair named by kLandmarks, the pillar's axis from the bands' moments.
#include <cstdint>

#include "core/camera/tilt_trig_kernel.hpp"
#include "turf/landmarks.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// The vertical "down" = (-s, c): the image tilt on the 2 deg grid, q14.
struct Down {
  std::int32_t c, s;
};

// A band's centroid (q8 px) and covariance (q8 px^2), rounded half up.
struct Moments {
  subpx_q8 x, y;
  std::int32_t xx, yy, xy;
};

// round(256 sum / n) for sum >= 0: |2 * 256 sum| < 2^28 for an 88 x 60 image.
subpx_q8 centroid(std::int32_t sum, std::int32_t n) { return (2 * kSubpxOne * sum + n) / (2 * n); }

std::int32_t covariance(std::int64_t n_sum_ab, std::int64_t sum_a_sum_b, std::int32_t n2) {
  std::int32_t q = 0;
  (void)div64_round((n_sum_ab - sum_a_sum_b) * kSubpxOne, n2, &q);  // |q| < 2^19 (a variance of 88 px at most)
  return q;
}

Moments moments_of(const ColourBlob& b) {
  const std::int32_t n = b.pixels, n2 = n * n;
  return Moments{centroid(b.sum_x, n), centroid(b.sum_y, n),
                 covariance(std::int64_t{n} * b.sum_xx, std::int64_t{b.sum_x} * b.sum_x, n2),
                 covariance(std::int64_t{n} * b.sum_yy, std::int64_t{b.sum_y} * b.sum_y, n2),
                 covariance(std::int64_t{n} * b.sum_xy, std::int64_t{b.sum_x} * b.sum_y, n2)};
}

// 12 var + 1 along the unit vector (a, b) (q14): the squared extent, q8 px^2.
std::int32_t extent_squared(const Moments& m, std::int32_t a, std::int32_t b) {
  const std::int64_t var = std::int64_t{a * a} * m.xx + std::int64_t{2 * a * b} * m.xy + std::int64_t{b * b} * m.yy;
  return static_cast<std::int32_t>(12 * round_shift(var, 2 * kQ14Shift) + kSubpxOne);
}

// A blob whose arithmetic below is defined: pixels in 1 .. the image, sums
// of x and y within the image (then every product fits its type).
bool plausible(const ColourBlob& b) {
  const std::int32_t n = b.pixels;
  return n >= 1 && n <= kImageWidth * kImageHeight && b.sum_x >= 0 && b.sum_x <= n * (kImageWidth - 1) &&
         b.sum_y >= 0 && b.sum_y <= n * (kImageHeight - 1);
}

bool near(const ColourBlob& p, const ColourBlob& o) {
  return o.x_min - p.x_max - 1 <= kStackGapPx && p.x_min - o.x_max - 1 <= kStackGapPx &&
         o.y_min - p.y_max - 1 <= kStackGapPx && p.y_min - o.y_max - 1 <= kStackGapPx;
}

// The centroids' offset from p to o along "down" (q8 times q14), or 0 unless
// it is within 26.6 deg of it (|along| >= 2 |across|).
std::int32_t along_vertical(const ColourBlob& p, const ColourBlob& o, const Down& d) {
  const std::int32_t dx = centroid(o.sum_x, o.pixels) - centroid(p.sum_x, p.pixels);
  const std::int32_t dy = centroid(o.sum_y, o.pixels) - centroid(p.sum_y, p.pixels);  // |.| < 2^15: sums < 2^30
  const std::int32_t along = -d.s * dx + d.c * dy, across = d.c * dx + d.s * dy;
  const std::uint32_t a = abs_u32(along), c = abs_u32(across);
  return a >= 2 * c ? along : 0;
}

// The partner of pink blob p: the largest unpaired blob of another pillar
// colour, near and along the vertical; -1 if none. *along its offset.
int partner(const ColourBlobs& blobs, int p, const bool* paired, const Down& d, std::int32_t* along) {
  int best = -1;
  for (int j = 0; j < blobs.count; ++j) {
    const ColourBlob& o = blobs.blobs[j];
    if (o.colour == kCdtPink || paired[j] || (best >= 0 && o.pixels <= blobs.blobs[best].pixels)) continue;
    if (!near(blobs.blobs[p], o)) continue;
    const std::int32_t a = along_vertical(blobs.blobs[p], o, d);
    if (a == 0) continue;
    best = j;
    *along = a;
  }
  return best;
}

int landmark_of(CdtBit top, CdtBit bottom) {
  for (int k = 0; k < kLandmarkCount; ++k) {
    if (kLandmarks[k].top == top && kLandmarks[k].bottom == bottom) return k;
  }
  return -1;
}

bool touches_border(const ColourBlob& b) {
  return b.x_min == 0 || b.y_min == 0 || b.x_max == kImageWidth - 1 || b.y_max == kImageHeight - 1;
}

// Half a band's height along "down": h (q8) times the q14 trig, halved, q8.
std::int32_t half_along(std::int32_t h, std::int32_t trig) { return round_shift32(h * trig, kQ14Shift + 1); }

// sqrt of a squared extent (q8 px^2): q8 px.
std::int32_t extent_of(std::int32_t squared) {
  return static_cast<std::int32_t>(isqrt32(static_cast<std::uint32_t>(squared) << kSubpxShift));
}

// Two bands' squared extents differ by more than the ratio kWidthRatioNum / kWidthRatioDen.
bool disagree(std::int32_t a2, std::int32_t b2) {
  const std::int32_t large = a2 > b2 ? a2 : b2, small = a2 > b2 ? b2 : a2;
  return std::int64_t{kWidthRatioDen * kWidthRatioDen} * large > std::int64_t{kWidthRatioNum * kWidthRatioNum} * small;
}

// A band's outer edge on the axis, its squared height and width (q8): the
// centroid moved half the height up (side -1, the top band) or down (+1).
struct Edge {
  subpx_q8 x, y;
  std::int32_t height2, width2;
};

Edge outer_edge(const ColourBlob& band, int side, const Down& d) {
  const Moments m = moments_of(band);
  Edge e{0, 0, extent_squared(m, -d.s, d.c), extent_squared(m, d.c, d.s)};
  const std::int32_t h = extent_of(e.height2);
  e.x = m.x - side * half_along(h, d.s);
  e.y = m.y + side * half_along(h, d.c);
  return e;
}

// The axis (T, B, M) and the status of a named pair.
void describe(const ColourBlob& top, const ColourBlob& bottom, const Down& d, LandmarkSighting* s) {
  const Edge t = outer_edge(top, -1, d), b = outer_edge(bottom, 1, d);
  s->top_x = t.x;
  s->top_y = t.y;
  s->bottom_x = b.x;
  s->bottom_y = b.y;
  s->centre_x = round_shift32(t.x + b.x, 1);
  s->centre_y = round_shift32(t.y + b.y, 1);
  s->clipped = touches_border(top) || touches_border(bottom);
  if (s->clipped) {
    s->status = Status::clipped_by_border;
  } else if (top.pixels < kMinBandPixels || bottom.pixels < kMinBandPixels) {
    s->status = Status::too_few_pixels;
  } else if (disagree(t.width2, b.width2) || disagree(t.height2, b.height2)) {
    s->status = Status::bands_disagree;
  } else {
    s->status = Status::ok;
  }
}

}  // namespace

Status pair_landmarks(const ColourBlobs& blobs, Angle phi, LandmarkSightings* out) noexcept {
  if (out == nullptr || blobs.count < 0 || blobs.count > kMaxColourBlobs) return Status::invalid_argument;
  for (int i = 0; i < blobs.count; ++i) {
    if (!plausible(blobs.blobs[i])) return Status::invalid_argument;
  }
  Down d{0, 0};
  tilt::trig_of_step(tilt::step_of(phi), &d.c, &d.s);
  bool paired[kMaxColourBlobs] = {};
  out->count = 0;
  out->dropped = 0;
  out->tilt = Status::ok;
  for (int p = 0; p < blobs.count; ++p) {
    if (blobs.blobs[p].colour != kCdtPink) continue;
    std::int32_t along = 0;
    const int o = partner(blobs, p, paired, d, &along);
    if (o < 0) continue;
    paired[o] = true;
    const int top = along > 0 ? p : o, bottom = along > 0 ? o : p;
    const int landmark = landmark_of(blobs.blobs[top].colour, blobs.blobs[bottom].colour);
    if (landmark < 0) continue;
    if (out->count == kMaxLandmarkSightings) {
      ++out->dropped;
      continue;
    }
    LandmarkSighting& s = out->sightings[out->count++];
    s = LandmarkSighting{};
    s.landmark = landmark;
    s.top_blob = top;
    s.bottom_blob = bottom;
    s.pixels = blobs.blobs[top].pixels + blobs.blobs[bottom].pixels;
    describe(blobs.blobs[top], blobs.blobs[bottom], d, &s);
  }
  return Status::ok;
}

}  // namespace turf
