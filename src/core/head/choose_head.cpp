// The active head (thesis sec. 7.2.1): the head pose whose readings would
// tell the samples most (docs/head.md: the criterion, its approximations,
// what they cost).
#include <cstdint>

#include "core/localization/line_kernel.hpp"
#include "core/localization/line_noise_model.hpp"
#include "core/numerics/grid_trig.hpp"
#include "head_kernel.hpp"
#include "turf/field.hpp"
#include "turf/head.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {

namespace {

using head_kernel::clamp_mm;

// The cloud over the moment samples: mean position (mm), variances and
// covariance of the position (mm^2), of the heading ((2^-16 turn)^2).
struct Spread {
  std::int32_t mean_x, mean_y;
  std::int64_t xx, xy, yy, tt;
};

Spread spread_of(const Pose* samples) noexcept {
  const std::int32_t x0 = clamp_mm(samples[0].x), y0 = clamp_mm(samples[0].y);
  std::int64_t s[7] = {};  // sums of dx, dy, dt, dx^2, dx dy, dy^2, dt^2
  for (int k = 0; k < kHeadMomentSamples; ++k) {
    // |dx|, |dy| < 2^16 (positions within +-kMaxHeadMm), |dt| <= 2^15.
    const std::int32_t dx = clamp_mm(samples[k].x) - x0, dy = clamp_mm(samples[k].y) - y0;
    const std::int32_t dt = (samples[k].theta - samples[0].theta).signed_bam() >> 16;
    s[0] += dx, s[1] += dy, s[2] += dt;
    s[3] += std::int64_t{dx} * dx, s[4] += std::int64_t{dx} * dy, s[5] += std::int64_t{dy} * dy;
    s[6] += std::int64_t{dt} * dt;
  }
  // n^2 var = n sum d^2 - (sum d)^2, exact (below 2^45); the means floored.
  // (A product, not a left shift: sum dx dy may be negative.)
  constexpr int n = kHeadMomentShift;
  constexpr std::int64_t m = kHeadMomentSamples;
  return Spread{x0 + static_cast<std::int32_t>(s[0] >> n), y0 + static_cast<std::int32_t>(s[1] >> n),
                (m * s[3] - s[0] * s[0]) >> (2 * n), (m * s[4] - s[0] * s[1]) >> (2 * n),
                (m * s[5] - s[1] * s[1]) >> (2 * n), (m * s[6] - s[2] * s[2]) >> (2 * n)};
}

// n^T S n (mm^2) times 2^extra for a unit vector n in q14; 0 if rounding
// makes it negative.
std::uint64_t along(const Spread& s, std::int32_t nx, std::int32_t ny, int extra) noexcept {
  const std::int64_t v = (nx * nx * s.xx + 2 * nx * ny * s.xy + ny * ny * s.yy) >> (28 - extra);
  return v > 0 ? static_cast<std::uint64_t>(v) : 0u;
}

// A reading's worth to the cloud in q8 bits (head.hpp's formula), at the
// cloud mean's distance: per wall/line (eq. 4.3.12-4.3.13 at the table's 16
// mm steps, the filter's zeta scale), per landmark (the filter's noise).
struct Worth {
  std::int32_t line[kFieldLineCount];
  std::int32_t landmark[kLandmarkCount];
};

Worth worth_of(const Spread& s, const FilterParams& params) noexcept {
  Worth w;  // every entry written below
  const auto tt = static_cast<std::uint64_t>(s.tt > 0 ? s.tt : 0);
  for (int f = 0; f < kFieldLineCount; ++f) {
    const SrlLine& line = kSrlLines.line[f];
    const std::int32_t c = round_shift32(kSrlLines.cos[line.direction], 16), sn = round_shift32(kSrlLines.sin[line.direction], 16);
    const std::int32_t gap = (line.rho >> kMmShift) - ((s.mean_y * c - s.mean_x * sn) >> 14);
    const std::int32_t k = ((gap < 0 ? -gap : gap) + 8) >> 4;  // the nearest 16 mm step
    const std::int32_t step = k < kLineNoiseSteps ? k : kLineNoiseSteps;
    const auto sigma_lambda = static_cast<std::uint64_t>(line_sigma_lambda_q4(step));
    // Eq. 4.3.13 in 1e-7 deg (below 2^28 within 4096 mm) to 2^-16 turn, 32-bit, times the scale.
    const auto zeta_e7 = static_cast<std::uint32_t>(line_noise_model::sigma_zeta_e7(16 * step));
    const std::uint64_t sigma_zeta = ((((zeta_e7 + 27466u) / 54932u) * params.line_zeta_sd_scale) >> 16) | 1u;
    w.line[f] = head_kernel::half_log2_ratio(along(s, -sn, c, 2 * kMmShift), sigma_lambda * sigma_lambda) +
                head_kernel::half_log2_ratio(tt, sigma_zeta * sigma_zeta);
  }
  // The bearing's sd in 2^-16 turn; (65536 / 2 pi)^2 turns rad^2 into (2^-16 turn)^2.
  const auto sigma_bearing = static_cast<std::uint64_t>((params.landmark_bearing_sd_deg_q16 + 180) / 360);
  constexpr std::uint64_t kTurnPerRad2 = 108791337u;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::int32_t dx = (kLandmarks[l].x >> kMm16Shift) - s.mean_x, dy = (kLandmarks[l].y >> kMm16Shift) - s.mean_y;
    // |dx|, |dy| < 34,200: the squares' sum fits 32 bits.
    const auto r = static_cast<std::int32_t>(isqrt32(static_cast<std::uint32_t>(dx * dx) + static_cast<std::uint32_t>(dy * dy)));
    const std::int32_t d = r < 1 ? 1 : r > kLandmarkDrawReachMm ? kLandmarkDrawReachMm : r;
    const std::int32_t ux = r > 0 ? dx * 16384 / r : 16384, uy = r > 0 ? dy * 16384 / r : 0;
    // Along the direction: the distance, sd max(share d, floor), in q4.
    std::int64_t sd = (std::int64_t{d} * kMmOne * params.landmark_distance_sd) >> 16;
    if (sd < params.landmark_distance_sd_min) sd = params.landmark_distance_sd_min;
    const auto sd2 = static_cast<std::uint64_t>(sd * sd);
    // Across it, with the heading: the bearing's variance (a_v / d^2 + tt)
    // against its sd, both times d^2 so that nothing is divided.
    const std::uint64_t d2 = std::uint64_t(d) * std::uint64_t(d);
    w.landmark[l] = head_kernel::half_log2_ratio(along(s, ux, uy, 2 * kMmShift), sd2) +
                    head_kernel::half_log2_ratio(along(s, -uy, ux, 0) * kTurnPerRad2 + tt * d2,
                                                 sigma_bearing * sigma_bearing * d2);
  }
  return w;
}

// The coordinate along line direction p's tangent (cos kappa, sin kappa) of
// (x, y): u_p of (-y, x), line_kernel::project's bits.
std::int32_t along_line(std::int32_t direction, std::int32_t x, std::int32_t y) noexcept {
  return line_kernel::project(direction, -y, x);
}

// sin and cos in q12 on move_particle's grid (the rays of the view's edges).
using Ray = grid_trig::SinCosQ12;

// One sample against wall/line f: the distance lambda (mm), the bearing of
// the foot of the perpendicular (counter-clockwise from the forward axis),
// the sample's coordinate w along the line's tangent t (mm) and the sign of
// t x n (the normal towards the line): +1 when n is t turned left.
struct LineFromSample {
  std::int32_t lambda, w, turn;
  Angle foot;
};

// Whether line f is in view (head.hpp): the point nearest the sample within
// the view's bearings (the foot, or where the nearer edge's ray meets the
// line, delta from the foot: lambda tan delta along it) within line_far and
// on the line's part inside the field [w_lo, w_hi], and the line beyond
// line_near at the farther edge. Every test multiplied out by cos delta (q12).
bool line_in_view(const LineFromSample& l, const HeadView& view, std::int32_t near, std::int32_t far,
                  std::int32_t w_lo, std::int32_t w_hi) noexcept {
  const std::uint32_t width = view.bearing_left.bam - view.bearing_right.bam;
  const std::uint32_t from_right = (l.foot - view.bearing_right).bam;  // counter-clockwise
  const std::uint32_t to_right = 0u - from_right, to_left = from_right - width;
  const bool inside = from_right <= width;
  const std::int32_t lambda = l.lambda * 4096;  // q12, below 2^29
  // The farther edge: the line reaches beyond line_near there (cos <= 0:
  // forever; at least lambda everywhere).
  if (l.lambda < near) {
    const Ray far_edge = grid_trig::sincos(Angle{inside ? (from_right > width / 2 ? from_right : width - from_right)
                                             : (to_right < to_left ? to_left : to_right)});
    if (far_edge.cos > 0 && lambda < near * far_edge.cos) return false;
  }
  if (inside) return lambda <= far * 4096 && l.w >= w_lo && l.w <= w_hi;
  // The nearer edge, delta from the foot (to the right: clockwise).
  const bool right_nearer = to_right < to_left;
  const Ray edge = grid_trig::sincos(Angle{right_nearer ? to_right : to_left});
  if (edge.cos <= 0 || lambda > far * edge.cos) return false;
  // Along the line from the foot, lambda tan delta times cos delta: lambda
  // sin delta, towards n turned left for the left edge.
  const std::int32_t offset = (right_nearer ? -l.turn : l.turn) * l.lambda * edge.sin;
  return offset >= (w_lo - l.w) * edge.cos && offset <= (w_hi - l.w) * edge.cos;
}

}  // namespace

Status choose_head(const ParticleFilter& filter, const HeadView* views, std::int32_t view_count,
                   FilterWorkspace* workspace, HeadChoice* out) noexcept {
  if (views == nullptr || workspace == nullptr || out == nullptr || view_count < 1 || view_count > kMaxHeadViews ||
      check_filter_params(filter.params) != Status::ok) {
    return Status::invalid_argument;
  }
  for (std::int32_t v = 0; v < view_count; ++v) {
    if (!head_kernel::view_is_valid(views[v])) return Status::invalid_argument;
  }
  // The moment samples: systematic, pointers at (2k + 1) W / (2 n) over the
  // weights shifted until their sum W fits 32 bits (no random draw).
  std::uint64_t total = 0;
  for (const Particle& p : filter.particles) total += p.weight;
  if (total == 0) return Status::domain_error;
  int shift = 0;
  while (total >> shift >= (std::uint64_t{1} << 32)) ++shift;
  auto sum = static_cast<std::uint32_t>(total);
  if (shift > 0) {
    sum = 0;
    for (const Particle& p : filter.particles) sum += p.weight >> shift;
  }
  Pose* samples = workspace->poses;
  std::uint32_t cumulative = 0, pointer = sum >> (kHeadMomentShift + 1);
  int k = 0;
  for (const Particle& p : filter.particles) {
    cumulative += p.weight >> shift;
    while (k < kHeadMomentSamples && cumulative > pointer) {
      samples[k++] = p.pose;
      pointer = static_cast<std::uint32_t>(((2 * std::uint64_t(k) + 1) * sum) >> (kHeadMomentShift + 1));
    }
  }
  // The sum is at least 1 (shifting stops while a weight is above 2^shift),
  // so the last pointer, (2n - 1) W / 2n, is below it: all n are taken.
  const Spread spread = spread_of(samples);
  const Worth worth = worth_of(spread, filter.params);

  // The lines by worth, best first: a view's best wall/line is the first in view.
  std::int32_t order[kFieldLineCount];
  for (int f = 0; f < kFieldLineCount; ++f) {
    int i = f;
    for (; i > 0 && worth.line[order[i - 1]] < worth.line[f]; --i) order[i] = order[i - 1];
    order[i] = f;
  }
  // The lines' parts inside the field, as coordinates along their tangents (mm).
  std::int32_t w_lo[kFieldLineCount], w_hi[kFieldLineCount];
  for (int f = 0; f < kFieldLineCount; ++f) {
    const SrlLine& line = kSrlLines.line[f];
    const std::int32_t a = along_line(line.direction, line.from_x >> kMmShift, line.from_y >> kMmShift);
    const std::int32_t b = along_line(line.direction, line.to_x >> kMmShift, line.to_y >> kMmShift);
    w_lo[f] = a < b ? a : b, w_hi[f] = a < b ? b : a;
  }

  HeadChoice choice;  // filled field by field: no memset in the core
  choice.view = 0;
  choice.view_count = view_count;
  for (std::uint32_t& score : choice.score) score = 0;
  for (int j = 0; j < kHeadMomentSamples; j += kHeadViewStride) {
    const Pose& p = samples[j];
    const std::int32_t x = clamp_mm(p.x), y = clamp_mm(p.y);
    LineFromSample lines[kFieldLineCount];
    for (int f = 0; f < kFieldLineCount; ++f) {
      const SrlLine& line = kSrlLines.line[f];
      const std::int32_t gap = (line.rho >> kMmShift) - line_kernel::project(line.direction, x, y);
      lines[f] = LineFromSample{gap >= 0 ? gap : -gap, along_line(line.direction, x, y), gap >= 0 ? 1 : -1,
                                (gap >= 0 ? line.foot_if_below : line.foot_if_above) - p.theta};
    }
    // The landmarks from the sample (mm) and the squares of their distances.
    std::int32_t lm_x[kLandmarkCount], lm_y[kLandmarkCount];
    std::uint32_t lm_d2[kLandmarkCount];
    for (int l = 0; l < kLandmarkCount; ++l) {
      lm_x[l] = (kLandmarks[l].x >> kMm16Shift) - x, lm_y[l] = (kLandmarks[l].y >> kMm16Shift) - y;
      // |.| < 34,200: the sum of the squares fits 32 bits.
      lm_d2[l] = static_cast<std::uint32_t>(lm_x[l] * lm_x[l]) + static_cast<std::uint32_t>(lm_y[l] * lm_y[l]);
    }
    for (std::int32_t v = 0; v < view_count; ++v) {
      const HeadView& view = views[v];
      std::int32_t gain = 0;  // the best wall/line in view (one reading of them a frame) ...
      const std::int32_t near = clamp_mm(view.line_near), far = clamp_mm(view.line_far);
      for (int i = 0; i < kFieldLineCount; ++i) {
        const std::int32_t f = order[i];
        const bool read = kFieldLines[f].kind == FeatureKind::wall ? view.walls : view.painted_lines;
        if (read && line_in_view(lines[f], view, near, far, w_lo[f], w_hi[f])) {
          gain = worth.line[f];
          break;
        }
      }
      if (view.landmarks) {  // ... plus every landmark in view
        const Ray right = grid_trig::sincos(p.theta + view.bearing_right);
        const Ray left = grid_trig::sincos(p.theta + view.bearing_left);
        const auto lm_near = static_cast<std::uint32_t>(clamp_mm(view.landmark_near));
        const auto lm_far = static_cast<std::uint32_t>(clamp_mm(view.landmark_far) < 46340 ? clamp_mm(view.landmark_far) : 46340);
        for (int l = 0; l < kLandmarkCount; ++l) {
          // q12 times |.| < 2^16: each product fits 29 bits.
          if (lm_d2[l] >= lm_near * lm_near && lm_d2[l] <= lm_far * lm_far &&
              right.cos * lm_y[l] - right.sin * lm_x[l] >= 0 && left.cos * lm_y[l] - left.sin * lm_x[l] <= 0) {
            gain += worth.landmark[l];
          }
        }
      }
      choice.score[v] += static_cast<std::uint32_t>(gain);
    }
  }
  for (std::int32_t v = 1; v < view_count; ++v) {
    if (choice.score[v] > choice.score[choice.view]) choice.view = v;
  }
  *out = choice;
  return Status::ok;
}

}  // namespace turf
