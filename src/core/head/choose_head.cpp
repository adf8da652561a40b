// The active head (thesis sec. 7.2.1): the head pose whose readings would
// tell the samples most (docs/head.md: the criterion, its approximations,
// what they cost).
#include <cstdint>

#include "core/localization/line_kernel.hpp"
#include "core/localization/line_noise_model.hpp"
#include "core/localization/weight_update.hpp"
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
// covariance of the position (mm^2), of the heading ((2^-16 turn)^2). Each
// fits 31 bits: positions within +-kMaxHeadMm and headings within half a
// turn of sample 0 vary by at most 32767^2 and 2^30.
struct Spread {
  std::int32_t mean_x, mean_y;
  std::int32_t xx, xy, yy, tt;
};

Spread spread_of(const Pose* samples) noexcept {
  const std::int32_t x0 = clamp_mm(samples[0].x), y0 = clamp_mm(samples[0].y);
  // The sums of dx, dy, dt (below 2^21) and of their squares and dx dy, each
  // in its own variable (an array of them would live on the stack).
  std::int32_t sx = 0, sy = 0, st = 0;
  std::int64_t sxx = 0, sxy = 0, syy = 0, stt = 0;
  for (int k = 0; k < kHeadMomentSamples; ++k) {
    // |dx|, |dy| < 2^16 (positions within +-kMaxHeadMm), |dt| <= 2^15.
    const std::int32_t dx = clamp_mm(samples[k].x) - x0, dy = clamp_mm(samples[k].y) - y0;
    const std::int32_t dt = (samples[k].theta - samples[0].theta).signed_bam() >> 16;
    sx += dx, sy += dy, st += dt;
    sxx += std::int64_t{dx} * dx, sxy += std::int64_t{dx} * dy, syy += std::int64_t{dy} * dy;
    stt += std::int64_t{dt} * dt;
  }
  // n^2 var = n sum d^2 - (sum d)^2, exact (below 2^45); the means floored.
  // (A product, not a left shift: sum dx dy may be negative.)
  constexpr int n = kHeadMomentShift;
  constexpr std::int64_t m = kHeadMomentSamples;
  const auto moment = [](std::int64_t n2_moment) { return static_cast<std::int32_t>(n2_moment >> (2 * n)); };
  return Spread{x0 + (sx >> n), y0 + (sy >> n), moment(m * sxx - std::int64_t{sx} * sx),
                moment(m * sxy - std::int64_t{sx} * sy), moment(m * syy - std::int64_t{sy} * sy),
                moment(m * stt - std::int64_t{st} * st)};
}

// n^T S n (mm^2) times 2^extra for a unit vector n in q14; 0 if rounding
// makes it negative. (Each weight fits 29 bits: one 32 x 32 multiply a term.)
std::uint64_t along(const Spread& s, std::int32_t nx, std::int32_t ny, int extra) noexcept {
  const std::int64_t v = (std::int64_t{nx * nx} * s.xx + std::int64_t{2 * nx * ny} * s.xy +
                          std::int64_t{ny * ny} * s.yy) >> (28 - extra);
  return v > 0 ? static_cast<std::uint64_t>(v) : 0u;
}

// A reading's worth to the cloud in q8 bits (head.hpp's formula), at the
// cloud mean's distance: per wall/line (eq. 4.3.12-4.3.13 at the table's 16
// mm steps, the filter's zeta scale), per landmark (the filter's noise).
struct Worth {
  std::int32_t line[kFieldLineCount];
  std::int32_t landmark[kLandmarkCount];
};

void worth_of(const Spread& s, const FilterParams& params, Worth* out) noexcept {
  Worth& w = *out;  // every entry written below
  const auto tt = static_cast<std::uint32_t>(s.tt > 0 ? s.tt : 0);
  // Per direction: the mean's u_p (mm) and the variance along the normal.
  std::int32_t mean_u[kLineDirections];
  std::uint64_t across[kLineDirections];
  for (int d = 0; d < kLineDirections; ++d) {
    const std::int32_t c = round_shift32(kSrlLines.cos[d], 16), sn = round_shift32(kSrlLines.sin[d], 16);
    mean_u[d] = (s.mean_y * c - s.mean_x * sn) >> 14;
    across[d] = along(s, -sn, c, 2 * kMmShift);
  }
  for (int f = 0; f < kFieldLineCount; ++f) {
    const SrlLine& line = kSrlLines.line[f];
    const std::int32_t gap = (line.rho >> kMmShift) - mean_u[line.direction];
    const std::int32_t k = ((gap < 0 ? -gap : gap) + 8) >> 4;  // the nearest 16 mm step
    const std::int32_t step = k < kLineNoiseSteps ? k : kLineNoiseSteps;
    const auto sigma_lambda = static_cast<std::uint32_t>(line_sigma_lambda_q4(step));  // below 2^16
    // Eq. 4.3.13 in 1e-7 deg (below 2^28 within 4096 mm) to 2^-16 turn, 32-bit, times the scale.
    const auto zeta_e7 = static_cast<std::uint32_t>(line_noise_model::sigma_zeta_e7(16 * step));
    const std::uint32_t sigma_zeta = ((((zeta_e7 + 27466u) / 54932u) * params.line_zeta_sd_scale) >> 16) | 1u;
    w.line[f] = head_kernel::half_log2_ratio(across[line.direction], sigma_lambda * sigma_lambda) +
                head_kernel::half_log2_ratio(tt, sigma_zeta * sigma_zeta);
  }
  // The bearing's sd in 2^-16 turn; (65536 / 2 pi)^2 turns rad^2 into (2^-16 turn)^2.
  const auto sigma_bearing = static_cast<std::uint32_t>((params.landmark_bearing_sd_deg_q16 + 180) / 360);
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
    const auto sd_q4 = static_cast<std::uint32_t>(sd);  // below 2^20 (d <= kLandmarkDrawReachMm)
    const std::uint64_t sd2 = std::uint64_t{sd_q4} * sd_q4;
    // Across it, with the heading: the bearing's variance (a_v / d^2 + tt)
    // against its sd, both times d^2 so that nothing is divided.
    const auto d2 = static_cast<std::uint32_t>(d * d);  // below 2^26
    w.landmark[l] = head_kernel::half_log2_ratio(along(s, ux, uy, 2 * kMmShift), sd2) +
                    head_kernel::half_log2_ratio(along(s, -uy, ux, 0) * kTurnPerRad2 + std::uint64_t{tt} * d2,
                                                 std::uint64_t{sigma_bearing * sigma_bearing} * d2);
  }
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
  if (l.lambda > far) return false;  // nearer than lambda nowhere (every test below agrees)
  const std::uint32_t width = view.bearing_left.bam - view.bearing_right.bam;
  const std::uint32_t from_right = (l.foot - view.bearing_right).bam;  // counter-clockwise
  const std::uint32_t to_right = 0u - from_right, to_left = from_right - width;
  const bool inside = from_right <= width;
  // Behind: the nearer edge 90 deg or more from the foot, where sincos's
  // cosine is <= 0 and the test below fails too.
  if (!inside && (to_right < to_left ? to_right : to_left) >= kAngleQuarterTurn.bam) return false;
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

// The moment samples: systematic, pointers at (2k + 1) W / (2 n) over the
// weights shifted right by `shift`, whose sum W fits 32 bits (no random
// draw). Shifted or not, one loop each: a shift by a variable costs a cycle a
// weight.
template <bool kShifted>
void take_samples(const Particle* particles, int shift, std::uint32_t sum, Pose* samples) noexcept {
  static_assert(kParticleCount % 4 == 0, "the particles go four at a time");
  const auto weight = [shift](const Particle& p) { return kShifted ? p.weight >> shift : p.weight; };
  std::uint32_t cumulative = 0, pointer = sum >> (kHeadMomentShift + 1);
  int k = 0;
  for (int i = 0; i < kParticleCount; i += 4) {
    // Four at a time past the particles no pointer falls among (the prefix
    // sums stay at most sum: no overflow).
    const std::uint32_t four =
        weight(particles[i]) + weight(particles[i + 1]) + weight(particles[i + 2]) + weight(particles[i + 3]);
    if (cumulative + four <= pointer) {
      cumulative += four;
      continue;
    }
    for (int j = i; j < i + 4; ++j) {
      cumulative += weight(particles[j]);
      while (cumulative > pointer) {
        samples[k++] = particles[j].pose;
        pointer = k < kHeadMomentSamples
                      ? static_cast<std::uint32_t>(((2 * std::uint64_t(k) + 1) * sum) >> (kHeadMomentShift + 1))
                      : 0xFFFFFFFFu;  // every sample taken: no pointer left (cumulative <= sum < 2^32)
      }
    }
  }
  // The sum is at least 1, so the last pointer, (2n - 1) W / 2n, is below
  // it: all n are taken.
}

// The samples from the filter's weights; false when they sum to 0.
bool draw_samples(const ParticleFilter& filter, Pose* samples) noexcept {
  const std::uint64_t total = weight_update::weight_sum(filter);
  if (total == 0) return false;
  if (total >> 32 == 0) {
    take_samples<false>(filter.particles, 0, static_cast<std::uint32_t>(total), samples);
    return true;
  }
  // The shift that brings the sum into 32 bits; then it is at least 1 (some
  // weight is above 2^shift).
  int shift = 0;
  while (total >> shift >= (std::uint64_t{1} << 32)) ++shift;
  std::uint32_t sum = 0;
  for (const Particle& p : filter.particles) sum += p.weight >> shift;
  take_samples<true>(filter.particles, shift, sum, samples);
  return true;
}

// What every sample's scoring shares, prepared once a call: the worths, the
// lines each kind of view reads in order of worth (a view's best wall/line is
// the first in view), the lines' parts inside the field, and per view its
// distances in whole mm.
struct ViewPlan {
  std::int32_t near, far;           // line_near, line_far
  std::uint32_t lm_near2, lm_far2;  // landmark_near^2, landmark_far^2 (mm^2)
  std::int32_t reads;               // walls (1), painted lines (2): Plan::read's row
};
struct Plan {
  Worth worth;
  std::int8_t read[4][kFieldLineCount];
  std::int32_t read_count[4];
  std::int32_t w_lo[kFieldLineCount], w_hi[kFieldLineCount];  // along the lines' tangents (mm)
  ViewPlan view[kMaxHeadViews];
};

void make_plan(const HeadView* views, std::int32_t view_count, Plan* plan) noexcept {
  const Worth& worth = plan->worth;
  std::int32_t order[kFieldLineCount];  // by worth, best first; equal worths by index
  for (int f = 0; f < kFieldLineCount; ++f) {
    int i = f;
    for (; i > 0 && worth.line[order[i - 1]] < worth.line[f]; --i) order[i] = order[i - 1];
    order[i] = f;
  }
  std::uint32_t rows = 0;  // the rows of read the views use
  for (std::int32_t v = 0; v < view_count; ++v) {
    const HeadView& view = views[v];
    const auto lm_near = static_cast<std::uint32_t>(clamp_mm(view.landmark_near));
    const auto lm_far = static_cast<std::uint32_t>(clamp_mm(view.landmark_far) < 46340 ? clamp_mm(view.landmark_far) : 46340);
    const std::int32_t reads = (view.walls ? 1 : 0) | (view.painted_lines ? 2 : 0);
    plan->view[v] = ViewPlan{clamp_mm(view.line_near), clamp_mm(view.line_far), lm_near * lm_near, lm_far * lm_far, reads};
    rows |= 1u << reads;
  }
  for (int reads = 0; reads < 4; ++reads) {
    std::int32_t n = 0;
    for (int i = 0; reads != 0 && (rows >> reads & 1u) != 0 && i < kFieldLineCount; ++i) {
      const std::int32_t f = order[i];
      if ((reads & (kFieldLines[f].kind == FeatureKind::wall ? 1 : 2)) != 0) plan->read[reads][n++] = static_cast<std::int8_t>(f);
    }
    plan->read_count[reads] = n;
  }
  for (int f = 0; f < kFieldLineCount; ++f) {
    const SrlLine& line = kSrlLines.line[f];
    const std::int32_t a = along_line(line.direction, line.from_x >> kMmShift, line.from_y >> kMmShift);
    const std::int32_t b = along_line(line.direction, line.to_x >> kMmShift, line.to_y >> kMmShift);
    plan->w_lo[f] = a < b ? a : b, plan->w_hi[f] = a < b ? b : a;
  }
}

// One sample's score for every view, added to score[v].
void score_sample(const Pose& p, const HeadView* views, std::int32_t view_count, const Plan& plan,
                  std::uint32_t* score) noexcept {
  const std::int32_t x = clamp_mm(p.x), y = clamp_mm(p.y);
  std::int32_t normal[kLineDirections], tangent[kLineDirections];  // the sample's u_p and w per direction
  for (int d = 0; d < kLineDirections; ++d) normal[d] = line_kernel::project(d, x, y), tangent[d] = along_line(d, x, y);
  LineFromSample lines[kFieldLineCount];
  for (int f = 0; f < kFieldLineCount; ++f) {
    const SrlLine& line = kSrlLines.line[f];
    const std::int32_t gap = (line.rho >> kMmShift) - normal[line.direction];
    lines[f] = LineFromSample{gap >= 0 ? gap : -gap, tangent[line.direction], gap >= 0 ? 1 : -1,
                              (gap >= 0 ? line.foot_if_below : line.foot_if_above) - p.theta};
  }
  // The landmarks from the sample (mm), the squares of their distances and
  // their octants.
  std::int32_t lm_x[kLandmarkCount], lm_y[kLandmarkCount];
  std::uint32_t lm_d2[kLandmarkCount], lm_octant[kLandmarkCount];
  for (int l = 0; l < kLandmarkCount; ++l) {
    lm_x[l] = (kLandmarks[l].x >> kMm16Shift) - x, lm_y[l] = (kLandmarks[l].y >> kMm16Shift) - y;
    // |.| < 34,200: the sum of the squares fits 32 bits.
    lm_d2[l] = static_cast<std::uint32_t>(lm_x[l] * lm_x[l]) + static_cast<std::uint32_t>(lm_y[l] * lm_y[l]);
    lm_octant[l] = head_kernel::octant_bit(lm_x[l], lm_y[l]);
  }
  for (std::int32_t v = 0; v < view_count; ++v) {
    const HeadView& view = views[v];
    const ViewPlan& vp = plan.view[v];
    std::int32_t gain = 0;  // the best wall/line in view (one reading of them a frame) ...
    for (std::int32_t i = 0; i < plan.read_count[vp.reads]; ++i) {
      const std::int32_t f = plan.read[vp.reads][i];
      if (line_in_view(lines[f], view, vp.near, vp.far, plan.w_lo[f], plan.w_hi[f])) {
        gain = plan.worth.line[f];
        break;
      }
    }
    if (view.landmarks) {  // ... plus every landmark in view
      const std::uint32_t octants = head_kernel::octants_near(p.theta + view.bearing_right, p.theta + view.bearing_left);
      // The edges' rays, made once a landmark passes the octants; (0, 0) is
      // "not yet": sincos never gives it.
      Ray right{0, 0}, left{0, 0};
      for (int l = 0; l < kLandmarkCount; ++l) {
        if (lm_d2[l] < vp.lm_near2 || lm_d2[l] > vp.lm_far2 || (lm_octant[l] & octants) == 0) continue;
        if (right.cos == 0 && right.sin == 0) {
          right = grid_trig::sincos(p.theta + view.bearing_right), left = grid_trig::sincos(p.theta + view.bearing_left);
        }
        // q12 times |.| < 2^16: each product fits 29 bits.
        if (right.cos * lm_y[l] - right.sin * lm_x[l] >= 0 && left.cos * lm_y[l] - left.sin * lm_x[l] <= 0) {
          gain += plan.worth.landmark[l];
        }
      }
    }
    score[v] += static_cast<std::uint32_t>(gain);
  }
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
  Pose* samples = workspace->poses;
  if (!draw_samples(filter, samples)) return Status::domain_error;
  Plan plan;  // what score_sample reads is written by worth_of and make_plan
  worth_of(spread_of(samples), filter.params, &plan.worth);
  make_plan(views, view_count, &plan);

  HeadChoice choice;  // filled field by field: no memset in the core
  choice.view = 0;
  choice.view_count = view_count;
  for (std::uint32_t& score : choice.score) score = 0;
  for (int j = 0; j < kHeadMomentSamples; j += kHeadViewStride) {
    score_sample(samples[j], views, view_count, plan, choice.score);
  }
  for (std::int32_t v = 1; v < view_count; ++v) {
    if (choice.score[v] > choice.score[choice.view]) choice.view = v;
  }
  *out = choice;
  return Status::ok;
}

}  // namespace turf
