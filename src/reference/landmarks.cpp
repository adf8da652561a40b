#include "reference/landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "turf/tables.hpp"

namespace turf {
namespace ref {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPink = 0;  // index of kCdtPink in kLandmarkColour

struct RunD {
  int y, x0, x1, colour;
};

// Every row's maximal runs of each colour, in the core's storage order (row
// after row; in a row by first pixel, ties in colour order); the runs beyond
// kMaxColourRuns are cut off and counted.
std::vector<RunD> colour_runs(const Frame& frame, int* dropped) {
  std::vector<RunD> runs;
  for (int y = 0; y < kImageHeight; ++y) {
    std::vector<RunD> row;
    for (int c = 0; c < kLandmarkColours; ++c) {
      for (int x = 0; x < kImageWidth; ++x) {
        if (!(frame.c[y][x] & kLandmarkColour[c])) continue;
        const int x0 = x;
        while (x + 1 < kImageWidth && (frame.c[y][x + 1] & kLandmarkColour[c])) ++x;
        row.push_back(RunD{y, x0, x, c});
      }
    }
    std::stable_sort(row.begin(), row.end(), [](const RunD& a, const RunD& b) { return a.x0 < b.x0; });
    runs.insert(runs.end(), row.begin(), row.end());
  }
  *dropped = std::max(0, static_cast<int>(runs.size()) - kMaxColourRuns);
  if (*dropped > 0) runs.resize(kMaxColourRuns);
  return runs;
}

// One 8-connected group of one colour and where it starts (raster order).
struct GroupD {
  int first_y, first_x, colour;
  ColourBlobD blob;
};

// The flood fill of one colour's pixels (those of the stored runs).
void fill_colour(const std::vector<std::vector<bool>>& on, int colour, std::vector<GroupD>* groups) {
  std::vector<std::vector<bool>> seen(kImageHeight, std::vector<bool>(kImageWidth, false));
  const auto at = [](const std::vector<std::vector<bool>>& m, int x, int y) {
    return m[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
  };
  const auto mark = [&seen](int x, int y) { seen[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = true; };
  for (int y0 = 0; y0 < kImageHeight; ++y0) {
    for (int x0 = 0; x0 < kImageWidth; ++x0) {
      if (!at(on, x0, y0) || at(seen, x0, y0)) continue;
      ColourBlobD b{kLandmarkColour[colour], 0, x0, y0, x0, y0, 0, 0, 0, 0, 0};
      std::vector<int> stack = {y0 * kImageWidth + x0};
      mark(x0, y0);
      while (!stack.empty()) {
        const int x = stack.back() % kImageWidth, y = stack.back() / kImageWidth;
        stack.pop_back();
        ++b.pixels;
        b.x_min = std::min(b.x_min, x);
        b.x_max = std::max(b.x_max, x);
        b.y_min = std::min(b.y_min, y);
        b.y_max = std::max(b.y_max, y);
        b.sum_x += x;
        b.sum_y += y;
        b.sum_xx += double{1.0} * x * x;
        b.sum_yy += double{1.0} * y * y;
        b.sum_xy += double{1.0} * x * y;
        for (int v = y - 1; v <= y + 1; ++v) {
          for (int u = x - 1; u <= x + 1; ++u) {
            if (u < 0 || u >= kImageWidth || v < 0 || v >= kImageHeight || !at(on, u, v) || at(seen, u, v)) continue;
            mark(u, v);
            stack.push_back(v * kImageWidth + u);
          }
        }
      }
      groups->push_back(GroupD{y0, x0, colour, b});
    }
  }
}

bool touches_border(const ColourBlobD& b) {
  return b.x_min <= 0 || b.y_min <= 0 || b.x_max >= kImageWidth - 1 || b.y_max >= kImageHeight - 1;
}

// round(num / den), ties toward +infinity (den > 0): docs/landmarks.md's
// "rounded half up", exact in integers.
std::int64_t half_up(std::int64_t num, std::int64_t den) {
  const std::int64_t a = 2 * num + den, b = 2 * den;
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// floor(sqrt(v)), exactly.
std::int64_t floor_sqrt(std::int64_t v) {
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

// "Down" (-s, c): phi on the Hough table's 2 deg grid (rounded half up, -180
// deg is 180), c and s from kHoughTrig (q14).
struct DownQ14 {
  std::int64_t c, s;
};

DownQ14 vertical(double phi_deg) {
  int k = static_cast<int>(std::floor(phi_deg / 2.0 + 0.5));
  if (k == -kHoughAngles) k = kHoughAngles;
  const int m = std::abs(k);
  if (m >= kHoughAngles) return DownQ14{-16384, 0};
  return DownQ14{kHoughTrig.cos[m], (k < 0 ? -1 : 1) * kHoughTrig.sin[m]};
}

// A band's centroid (q8 px), covariance (q8 px^2) and squared extents 12 var +
// 256 along "down" and across it (q8 px^2), all rounded half up.
struct BandQ8 {
  std::int64_t mx, my, height2, width2;
};

BandQ8 band_moments(const ColourBlobD& b, const DownQ14& d) {
  const auto n = static_cast<std::int64_t>(b.pixels);
  const auto sx = static_cast<std::int64_t>(b.sum_x), sy = static_cast<std::int64_t>(b.sum_y);
  const std::int64_t vxx = half_up(256 * (n * static_cast<std::int64_t>(b.sum_xx) - sx * sx), n * n);
  const std::int64_t vyy = half_up(256 * (n * static_cast<std::int64_t>(b.sum_yy) - sy * sy), n * n);
  const std::int64_t vxy = half_up(256 * (n * static_cast<std::int64_t>(b.sum_xy) - sx * sy), n * n);
  const std::int64_t along = half_up(d.s * d.s * vxx - 2 * d.s * d.c * vxy + d.c * d.c * vyy, std::int64_t{1} << 28);
  const std::int64_t across = half_up(d.c * d.c * vxx + 2 * d.s * d.c * vxy + d.s * d.s * vyy, std::int64_t{1} << 28);
  return BandQ8{half_up(256 * sx, n), half_up(256 * sy, n), 12 * along + 256, 12 * across + 256};
}

// Empty rows or columns between two intervals (0 when they overlap or touch).
int gap(int a_min, int a_max, int b_min, int b_max) {
  return std::max(0, std::max(a_min, b_min) - std::min(a_max, b_max) - 1);
}

// P's partner by the rules of "Pairs" (-1: none); *along for the one chosen.
int partner(const ColourBlobsD& blobs, std::size_t p, const std::vector<bool>& taken, const DownQ14& d,
            std::int64_t* along_out) {
  const ColourBlobD& P = blobs.blobs[p];
  const BandQ8 mp = band_moments(P, d);
  int best = -1;
  for (std::size_t o = 0; o < blobs.blobs.size(); ++o) {
    const ColourBlobD& O = blobs.blobs[o];
    if (O.colour == kCdtPink || taken[o]) continue;
    if (gap(P.x_min, P.x_max, O.x_min, O.x_max) > kStackGapPx ||
        gap(P.y_min, P.y_max, O.y_min, O.y_max) > kStackGapPx) {
      continue;
    }
    const BandQ8 mo = band_moments(O, d);
    const std::int64_t dx = mo.mx - mp.mx, dy = mo.my - mp.my;  // D = m(O) - m(P), q8
    const std::int64_t along = -d.s * dx + d.c * dy, across = d.c * dx + d.s * dy;
    if (along == 0 || std::llabs(along) < 2 * std::llabs(across)) continue;
    if (best >= 0 && O.pixels <= blobs.blobs[static_cast<std::size_t>(best)].pixels) continue;
    best = static_cast<int>(o);
    *along_out = along;
  }
  return best;
}

int landmark_named(CdtBit top, CdtBit bottom) {
  for (int k = 0; k < kLandmarkCount; ++k) {
    if (kLandmarks[k].top == top && kLandmarks[k].bottom == bottom) return k;
  }
  return -1;
}

Status usability(const ColourBlobD& t, const ColourBlobD& b, const BandQ8& mt, const BandQ8& mb) {
  if (touches_border(t) || touches_border(b)) return Status::clipped_by_border;
  if (t.pixels < kMinBandPixels || b.pixels < kMinBandPixels) return Status::too_few_pixels;
  const auto disagree = [](std::int64_t p, std::int64_t q) {
    return kWidthRatioDen * kWidthRatioDen * std::max(p, q) > kWidthRatioNum * kWidthRatioNum * std::min(p, q);
  };
  if (disagree(mt.width2, mb.width2) || disagree(mt.height2, mb.height2)) return Status::bands_disagree;
  return Status::ok;
}

// The sighting of a pair: its name, the axis points from the moments (q8 as
// "Moments" rounds them, here in pixels), its status.
SightingD make_sighting(const ColourBlobsD& blobs, int top, int bottom, const DownQ14& d) {
  const ColourBlobD& t = blobs.blobs[static_cast<std::size_t>(top)];
  const ColourBlobD& b = blobs.blobs[static_cast<std::size_t>(bottom)];
  SightingD out{};
  out.landmark = landmark_named(t.colour, b.colour);
  out.top_blob = top;
  out.bottom_blob = bottom;
  out.pixels = t.pixels + b.pixels;
  const BandQ8 mt = band_moments(t, d), mb = band_moments(b, d);
  const std::int64_t ht = floor_sqrt(256 * mt.height2), hb = floor_sqrt(256 * mb.height2);  // q8
  // T = m_top - (h_top / 2) (-s, c), B = m_bottom + (h_bottom / 2) (-s, c), M between.
  const std::int64_t tx = mt.mx + half_up(ht * d.s, 1 << 15), ty = mt.my - half_up(ht * d.c, 1 << 15);
  const std::int64_t bx = mb.mx - half_up(hb * d.s, 1 << 15), by = mb.my + half_up(hb * d.c, 1 << 15);
  const auto px = [](std::int64_t q8) { return static_cast<double>(q8) / 256.0; };
  out.top_x = px(tx);
  out.top_y = px(ty);
  out.bottom_x = px(bx);
  out.bottom_y = px(by);
  out.centre_x = px(half_up(tx + bx, 2));
  out.centre_y = px(half_up(ty + by, 2));
  out.top_mx = px(mt.mx);
  out.top_my = px(mt.my);
  out.bottom_mx = px(mb.mx);
  out.bottom_my = px(mb.my);
  // Half the bands' mean width across (c, s), for the width rule (the root of q8 px^2 is in 1/16 px).
  const double half_w =
      (std::sqrt(static_cast<double>(mt.width2)) + std::sqrt(static_cast<double>(mb.width2))) / 16.0 / 4.0;
  out.half_width_x = half_w * static_cast<double>(d.c) / 16384.0;
  out.half_width_y = half_w * static_cast<double>(d.s) / 16384.0;
  out.clipped = touches_border(t) || touches_border(b);
  out.status = usability(t, b, mt, mb);
  return out;
}

// A ray N = R (1, u, v) of Sigma_robot and its horizontal length.
struct RayD {
  double x, y, z, horizontal;
};

RayD ray(const Transform& transform, const CameraConstants& camera, CameraKind kind, double x_px, double y_px) {
  double u = 0, v = 0;
  camera_ray(camera, kind, x_px, y_px, &u, &v);
  const double (&t)[4][4] = transform.t;
  RayD r{t[0][0] + t[0][1] * u + t[0][2] * v, t[1][0] + t[1][1] * u + t[1][2] * v,
         t[2][0] + t[2][1] * u + t[2][2] * v, 0};
  r.horizontal = std::hypot(r.x, r.y);
  return r;
}

bool in_image(const CameraConstants& camera, double x, double y) {
  return x >= -0.5 && x <= camera.width - 0.5 && y >= -0.5 && y <= camera.height - 0.5;
}

// The fixed-point formats hold tan e below 2 (an elevation under 63.4 deg).
bool tan_overflows(const RayD& r) { return std::fabs(r.z) >= 2 * r.horizontal; }

// The moments average the columns, and a column x mm from the axis sees the
// front sqrt(R^2 - x^2) before it: on average pi R / 4 (docs/landmarks.md).
double front_depth_mm() { return kPi * mm(kLandmarkRadius) / 4; }

// The distance from the lens to the pillar's axis along M's horizontal direction, by `rule`.
Status axis_distance(const Transform& transform, const CameraConstants& camera, CameraKind kind,
                     LandmarkDistanceRule rule, const SightingD& s, const RayD& m, double* d) {
  if (rule == LandmarkDistanceRule::width) {
    const RayD a = ray(transform, camera, kind, s.centre_x - s.half_width_x, s.centre_y - s.half_width_y);
    const RayD b = ray(transform, camera, kind, s.centre_x + s.half_width_x, s.centre_y + s.half_width_y);
    const double alpha = std::atan2(std::fabs(a.x * b.y - a.y * b.x), a.x * b.x + a.y * b.y);
    if (!(alpha > 0)) return Status::domain_error;
    *d = mm(kLandmarkRadius) / std::sin(alpha / 2);
    return Status::ok;
  }
  if (rule == LandmarkDistanceRule::boundary) {
    if (tan_overflows(m)) return Status::overflow;
    const double tan_m = m.z / m.horizontal, d_front = (300.0 - transform.t[2][3]) / tan_m;
    if (!(d_front > 0) || !std::isfinite(d_front)) return Status::domain_error;
    *d = d_front + front_depth_mm();
    return Status::ok;
  }
  // The outer edges (200 mm apart in height) or, by the centres rule, the bands' centroids (100 mm apart).
  const bool centres = rule == LandmarkDistanceRule::centres;
  const RayD t = ray(transform, camera, kind, centres ? s.top_mx : s.top_x, centres ? s.top_my : s.top_y);
  const RayD b = ray(transform, camera, kind, centres ? s.bottom_mx : s.bottom_x, centres ? s.bottom_my : s.bottom_y);
  if (t.horizontal < 0x1p-30 || b.horizontal < 0x1p-30) return Status::domain_error;  // a vertical ray, as M's
  if (tan_overflows(t) || tan_overflows(b)) return Status::overflow;
  const double tan_t = t.z / t.horizontal, tan_b = b.z / b.horizontal;
  if (tan_t <= tan_b) return Status::domain_error;
  *d = (centres ? mm(kLandmarkBandsHeight) / 2 : mm(kLandmarkBandsHeight)) / (tan_t - tan_b) + front_depth_mm();
  return Status::ok;
}

}  // namespace

ColourBlobsD find_colour_blobs(const Frame& frame) {
  ColourBlobsD out;
  const std::vector<RunD> runs = colour_runs(frame, &out.runs_dropped);
  std::vector<GroupD> groups;
  for (int c = 0; c < kLandmarkColours; ++c) {
    std::vector<std::vector<bool>> on(kImageHeight, std::vector<bool>(kImageWidth, false));
    for (const RunD& r : runs) {
      if (r.colour != c) continue;
      for (int x = r.x0; x <= r.x1; ++x) on[static_cast<std::size_t>(r.y)][static_cast<std::size_t>(x)] = true;
    }
    fill_colour(on, c, &groups);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const GroupD& a, const GroupD& b) {
    if (a.first_y != b.first_y) return a.first_y < b.first_y;
    if (a.first_x != b.first_x) return a.first_x < b.first_x;
    return a.colour < b.colour;
  });
  for (const GroupD& g : groups) {
    if (g.blob.pixels < kMinBlobPixels) continue;
    if (static_cast<int>(out.blobs.size()) < kMaxColourBlobs) {
      out.blobs.push_back(g.blob);
    } else {
      ++out.blobs_dropped;
    }
  }
  return out;
}

ColourBlobsD from_core(const ColourBlobs& blobs) {
  ColourBlobsD out;
  out.runs_dropped = blobs.runs_dropped;
  out.blobs_dropped = blobs.blobs_dropped;
  for (int k = 0; k < blobs.count && k < kMaxColourBlobs; ++k) {
    const ColourBlob& b = blobs.blobs[k];
    out.blobs.push_back(ColourBlobD{b.colour, b.pixels, b.x_min, b.y_min, b.x_max, b.y_max, double{1.0} * b.sum_x,
                                    double{1.0} * b.sum_y, double{1.0} * b.sum_xx, double{1.0} * b.sum_yy,
                                    double{1.0} * b.sum_xy});
  }
  return out;
}

SightingsD pair_landmarks(const ColourBlobsD& blobs, double phi_deg) {
  SightingsD out;
  const DownQ14 d = vertical(phi_deg);
  std::vector<bool> taken(blobs.blobs.size(), false);
  for (std::size_t p = 0; p < blobs.blobs.size(); ++p) {
    if (blobs.blobs[p].colour != kLandmarkColour[kPink]) continue;
    std::int64_t along = 0;
    const int o = partner(blobs, p, taken, d, &along);
    if (o < 0) continue;
    taken[static_cast<std::size_t>(o)] = true;  // also when the pair is not reported
    if (static_cast<int>(out.sightings.size()) == kMaxLandmarkSightings) {
      ++out.dropped;
      continue;
    }
    const int pink = static_cast<int>(p);
    out.sightings.push_back(along > 0 ? make_sighting(blobs, pink, o, d) : make_sighting(blobs, o, pink, d));
  }
  return out;
}

void measure_landmark(const Transform& transform, const CameraConstants& camera, CameraKind kind,
                      LandmarkDistanceRule rule, SightingD* sighting) {
  SightingD& s = *sighting;
  if (s.status != Status::ok) return;
  if (!in_image(camera, s.top_x, s.top_y) || !in_image(camera, s.bottom_x, s.bottom_y) ||
      !in_image(camera, s.centre_x, s.centre_y)) {
    s.status = Status::outside_image;
    return;
  }
  const RayD m = ray(transform, camera, kind, s.centre_x, s.centre_y);
  // Vertical to within the core's resolution (q30), as image_tilt's test.
  if (m.horizontal < 0x1p-30) {
    s.status = Status::domain_error;
    return;
  }
  double d = 0;
  s.status = axis_distance(transform, camera, kind, rule, s, m, &d);
  if (s.status != Status::ok) return;
  const double px = transform.t[0][3] + d * m.x / m.horizontal, py = transform.t[1][3] + d * m.y / m.horizontal;
  s.distance_mm = std::hypot(px, py);
  s.bearing_deg = std::atan2(-px, py) * 180.0 / kPi;
}

LandmarksD extract_landmarks(const Frame& frame, const Transform& transform, const CameraConstants& camera,
                             CameraKind kind, LandmarkDistanceRule rule) {
  LandmarksD out;
  out.blobs = find_colour_blobs(frame);
  double phi_deg = 0;
  out.sightings.tilt = image_tilt(transform, &phi_deg);
  if (out.sightings.tilt != Status::ok) return out;
  const Status tilt = out.sightings.tilt;
  out.sightings = pair_landmarks(out.blobs, phi_deg);
  out.sightings.tilt = tilt;
  for (SightingD& s : out.sightings.sightings) measure_landmark(transform, camera, kind, rule, &s);
  return out;
}

}  // namespace ref
}  // namespace turf
