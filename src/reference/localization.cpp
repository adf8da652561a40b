#include "reference/localization.hpp"

#include <algorithm>
#include <cmath>

#include "reference/localization_units.hpp"
#include "turf/field.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace ref {

using namespace detail;  // localization_units.hpp

namespace {

double rad(double deg) { return deg * (kPi / 180.0); }
double deg(double rad) { return rad * (180.0 / kPi); }
// round(v) by the library's rule: to nearest, ties toward +infinity.
double round_half_up(double v) { return std::floor(v + 0.5); }

// The candidates of a kind (eq. 4.3.16-4.3.18): the 8 walls, the 3 painted lines, all 11.
void candidates(LineKind kind, int* first, int* count) {
  *first = kind == LineKind::line ? 8 : 0;
  *count = kind == LineKind::wall ? 8 : kind == LineKind::line ? 3 : kFieldLineCount;
}

}  // namespace

// ------------------------------------------------------------------ formats

double deg_of(Angle a) { return a.signed_bam() * kDegPerBam; }

double wrap_deg(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

PoseD from_core(const Pose& p) { return PoseD{p.x / kQ4, p.y / kQ4, deg_of(p.theta)}; }
OdometryD from_core(const Odometry& o) { return OdometryD{o.dx / kQ4, o.dy / kQ4, deg_of(o.dtheta)}; }
LineReadingD from_core(const LineReading& r) { return LineReadingD{r.kind, r.lambda / kQ4, deg_of(r.zeta)}; }
LandmarkReadingD from_core(const LandmarkReading& r) {
  return LandmarkReadingD{r.landmark, r.distance / kQ4, deg_of(r.bearing)};
}

std::uint32_t bam_of(double d) {
  double v = std::fmod(round_half_up(d / kDegPerBam), kTwo32);
  if (v < 0) v += kTwo32;
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(v));
}

// ------------------------------------------------------------------ predict

SpreadD step_spread(const Odometry& o, const FilterParams& p) {
  const double length = std::hypot(o.dx / kQ4, o.dy / kQ4);
  return SpreadD{length, std::max(p.translation_noise / kQ16 * length, p.translation_noise_min / kQ4),
                 p.rotation_noise_deg_q16 / kQ16 + p.rotation_per_turn / kQ16 * std::fabs(deg_of(o.dtheta))};
}

OdometryD noisy_odometry(const Odometry& o, const StepNoise& n, const StepSpread& s) {
  // Each product is below 2^47: exact.
  const double t = s.translation_sd, r = s.rotation_sd_bam;
  const double r_q16_turn = round_half_up(r / 65536.0);
  return OdometryD{(o.dx + round_half_up(n.n_x * t / 4096.0)) / kQ4, (o.dy + round_half_up(n.n_y * t / 4096.0)) / kQ4,
                   deg_of(o.dtheta) + 16.0 * n.n_theta * r_q16_turn * kDegPerBam};
}

OdometryD noisy_odometry(const OdometryD& o, double n_x, double n_y, double n_theta, const SpreadD& s) {
  return OdometryD{o.dx + n_x * s.translation_mm, o.dy + n_y * s.translation_mm, o.dtheta + n_theta * s.rotation_deg};
}

PoseD move(const PoseD& p, const OdometryD& d) {
  const double t = rad(p.theta), c = std::cos(t), s = std::sin(t);
  // The robot's right axis is (sin, -cos), its forward axis (cos, sin) (eq. 4.3.5).
  return PoseD{p.x + d.dx * s + d.dy * c, p.y - d.dx * c + d.dy * s, p.theta + d.dtheta};
}

GridSinCosD grid_sincos(double deg) {
  const double k = std::fmod(round_half_up(bam_of(deg) / 2097152.0), 2048.0);
  const double a = k * (kPi / 1024.0);
  return GridSinCosD{std::round(4096.0 * std::sin(a)), std::round(4096.0 * std::cos(a))};
}

PoseD move_on_grid(const PoseD& p, const OdometryD& d) {
  const GridSinCosD g = grid_sincos(p.theta);
  const double s = g.sin, c = g.cos;
  const double dx = d.dx * kQ4, dy = d.dy * kQ4;  // whole 1/16 mm: every product and sum below is exact
  return PoseD{p.x + round_half_up((dx * s + dy * c) / 4096.0) / kQ4,
               p.y + round_half_up((dy * s - dx * c) / 4096.0) / kQ4, p.theta + d.dtheta};
}

// ------------------------------------------------------------------ weigh

LineSigmaD line_sigma(double l) {
  return LineSigmaD{0.0002 * l * l - 0.0869 * l + 19.695,        // (4.3.12)
                    0.0000007 * l * l + 0.0007 * l + 3.3993};    // (4.3.13)
}

CandidateD line_candidate(const PoseD& p, int j) {
  const FieldLine& f = kFieldLines[j];
  const double rho = f.rho / kQ16, k = rad(deg_of(f.kappa)), th = rad(p.theta);
  const double c = p.x * std::cos(k) + p.y * std::sin(k);
  // Eq. 4.3.7-4.3.8: the foot of the perpendicular in Sigma_robot.
  const double xr = -rho * std::cos(th - k) + c * std::sin(th - k) - p.x * std::sin(th) + p.y * std::cos(th);
  const double yr = rho * std::sin(th - k) + c * std::cos(th - k) - p.x * std::cos(th) - p.y * std::sin(th);
  const double lambda = std::hypot(xr, yr);  // (4.3.9)
  if (lambda < 1e-9) return CandidateD{0.0, wrap_deg(deg_of(f.kappa) + 90.0 - p.theta)};
  return CandidateD{lambda, deg(std::atan2(-xr, yr))};  // (4.3.10)
}

namespace {
double clamped(double lambda) { return std::clamp(lambda, 0.0, kLineNoiseLimit / kQ4); }
double zeta_scale(const FilterParams& params) { return params.line_zeta_sd_scale / kQ16; }
}  // namespace

double line_likelihood(const PoseD& p, const LineReadingD& r, const FilterParams& params, Cutoff cutoff,
                       ZetaNoiseAt zeta_at) {
  int first = 0, count = 0;
  candidates(r.kind, &first, &count);
  const double scale = zeta_scale(params), zeta_sd_read = line_sigma(clamped(r.lambda)).zeta * scale;
  double sum = 0;
  for (int j = first; j < first + count; ++j) {
    const CandidateD c = line_candidate(p, j);
    // The core's table is clamped beyond 4096 mm too.
    const LineSigmaD at_j = line_sigma(clamped(c.lambda_j));
    const LineSigmaD s{at_j.lambda, zeta_at == ZetaNoiseAt::reading ? zeta_sd_read : at_j.zeta * scale};
    const double dl = r.lambda - c.lambda_j, dz = wrap_deg(r.zeta - c.zeta_j);
    const double e = dl * dl / (2 * s.lambda * s.lambda) + dz * dz / (2 * s.zeta * s.zeta);
    if (cutoff == Cutoff::exponent16 && e >= 16.0) continue;
    sum += std::exp(-e) / (2 * kPi * s.lambda * s.zeta);  // (4.3.14)
  }
  return sum / count;
}

double line_best(const LineReadingD& r, const FilterParams& params) {
  int first = 0, count = 0;
  candidates(r.kind, &first, &count);
  const LineSigmaD s = line_sigma(clamped(r.lambda));
  return 1.0 / (2 * kPi * s.lambda * s.zeta * zeta_scale(params)) / count;
}

namespace {

double landmark_sd(double d, const FilterParams& p) {
  return std::max(p.landmark_distance_sd / kQ16 * d, p.landmark_distance_sd_min / kQ4);
}

}  // namespace

double landmark_likelihood(const PoseD& p, const LandmarkReadingD& r, const FilterParams& params, Cutoff cutoff) {
  const Landmark& l = kLandmarks[r.landmark];
  const double vx = l.x / kQ16 - p.x, vy = l.y / kQ16 - p.y;
  const double ux = std::cos(rad(p.theta + r.bearing)), uy = std::sin(rad(p.theta + r.bearing));
  // Along the read direction the read distance, across it nothing (landmark_kernel.hpp).
  const double along = vx * ux + vy * uy, across = vy * ux - vx * uy;
  const double sd = landmark_sd(r.distance, params), sb = params.landmark_bearing_sd_deg_q16 / kQ16;
  const double lateral = r.distance * rad(sb);
  const double dd = r.distance - along;
  const double e = dd * dd / (2 * sd * sd) + across * across / (2 * lateral * lateral);
  if (cutoff == Cutoff::exponent16 && e >= 16.0) return 0;
  return std::exp(-e) / (2 * kPi * sd * sb);
}

double landmark_best(const LandmarkReadingD& r, const FilterParams& params) {
  return 1.0 / (2 * kPi * landmark_sd(r.distance, params) * (params.landmark_bearing_sd_deg_q16 / kQ16));
}

WeighD weigh(const std::vector<double>& w, const std::vector<double>& l, double total) {
  WeighD out{w, 0.0, 0};
  double sum = 0, sum_w = 0;
  std::vector<double> products(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    products[i] = w[i] * l[i];  // (4.2.1)
    sum += products[i];
    sum_w += w[i];
    out.nonzero += products[i] > 0 ? 1 : 0;
  }
  if (sum <= 0) return out;
  out.mean = sum / sum_w;
  for (std::size_t i = 0; i < w.size(); ++i) out.weights[i] = products[i] / sum * total;  // (4.2.2)
  return out;
}

// ------------------------------------------------------------------ re-place

std::vector<int> resample_indices(const std::vector<std::uint32_t>& weights, std::uint32_t u) {
  std::uint64_t sum = 0;
  for (const std::uint32_t w : weights) sum += w;
  int shift = 0;
  while ((sum >> shift) > 0xFFFFFFFFu) ++shift;  // the shift that brings the sum's top bit to 2^31
  std::vector<std::uint64_t> nc(weights.size());  // N C_i
  std::uint64_t c = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    c += weights[i] >> shift;
    nc[i] = kN * c;
  }
  const std::uint64_t total = c;
  std::vector<int> out;
  if (total == 0) return out;
  const std::uint64_t r = (std::uint64_t{u} * total) >> 32;  // floor(u W / 2^32) < W
  for (std::size_t k = 0; k < kN; ++k) {
    const std::uint64_t pointer = r + k * total;
    const auto it = std::upper_bound(nc.begin(), nc.end(), pointer);  // the first N C_i > pointer
    out.push_back(static_cast<int>(std::min<std::ptrdiff_t>(it - nc.begin(), static_cast<std::ptrdiff_t>(kN) - 1)));
  }
  return out;
}

std::vector<int> resample_indices(const std::vector<double>& weights, std::uint32_t u) {
  std::vector<double> cumulative(weights.size());
  double c = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) cumulative[i] = c += weights[i];
  std::vector<int> out;
  if (c <= 0) return out;
  const double r = u / kTwo32 * c;
  for (std::size_t k = 0; k < kN; ++k) {
    const double pointer = (r + static_cast<double>(k) * c) / static_cast<double>(kN);
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pointer);
    out.push_back(
        static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative.begin(), static_cast<std::ptrdiff_t>(kN) - 1)));
  }
  return out;
}

// ------------------------------------------------------------------ estimate

EstimateD estimate(const std::vector<PoseD>& poses, const std::vector<double>& w) {
  EstimateD e{false, PoseD{0, 0, 0}, 0, 0, 0};
  double sw = 0, sx = 0, sy = 0, sc = 0, ss = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    sw += w[i];
    sx += w[i] * poses[i].x;
    sy += w[i] * poses[i].y;
    sc += w[i] * std::cos(rad(poses[i].theta));
    ss += w[i] * std::sin(rad(poses[i].theta));
  }
  if (sw <= 0 || (sc == 0 && ss == 0)) return e;
  e.ok = true;
  e.mean = PoseD{sx / sw, sy / sw, deg(std::atan2(ss, sc))};
  double qx = 0, qy = 0, qt = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double dx = poses[i].x - e.mean.x, dy = poses[i].y - e.mean.y;
    const double dt = wrap_deg(poses[i].theta - e.mean.theta);
    qx += w[i] * dx * dx;
    qy += w[i] * dy * dy;
    qt += w[i] * dt * dt;
  }
  e.sd_x = std::sqrt(qx / sw);
  e.sd_y = std::sqrt(qy / sw);
  e.sd_theta = std::sqrt(qt / sw);
  return e;
}

// ------------------------------------------------------------------ drawing from a reading

bool inside_field(double x, double y) {
  return std::fabs(x) <= 1400.0 && std::fabs(y) <= 900.0 && std::fabs(x) + std::fabs(y) <= 2000.0;
}

bool draw_from_line(const LineReadingD& r, int attempts, Rng* rng, PoseD* out) {
  int first = 0, count = 0;
  candidates(r.kind, &first, &count);
  // The noise model as localization.hpp tabulates it: clamped beyond 4096 mm.
  const LineSigmaD s = line_sigma(std::min(r.lambda, 16.0 * kLineNoiseSteps));
  for (int a = 0; a < attempts; ++a) {
    const int j = first + static_cast<int>(std::floor(rng_next(rng) * static_cast<double>(count) / kTwo32));
    const FieldLine& f = kFieldLines[j];
    const SrlLine& seg = kSrlLines.line[j];
    const double t = rng_next(rng) / kTwo32;
    const double px = seg.from_x / kQ4 + t * (seg.to_x - seg.from_x) / kQ4;
    const double py = seg.from_y / kQ4 + t * (seg.to_y - seg.from_y) / kQ4;
    // A wall's robot is on the field's side, below the line (u < rho) where rho > 0.
    const bool below = j < 8 ? f.rho > 0 : (rng_next(rng) >> 31) != 0;
    const StepNoise n = step_noise(rng);  // n_x for lambda, n_y for zeta
    const double lambda = clamp(r.lambda + n.n_x / 4096.0 * s.lambda, 0.0, kPoseLimitMm);
    const double zeta = r.zeta + n.n_y / 4096.0 * s.zeta;
    const double k = rad(deg_of(f.kappa)), side = below ? -1.0 : 1.0;
    // u = y cos(kappa) - x sin(kappa) grows along (-sin kappa, cos kappa).
    const double x = px - side * lambda * std::sin(k), y = py + side * lambda * std::cos(k);
    if (!inside_field(x, y)) continue;
    *out = PoseD{x, y, deg_of(f.kappa) + (below ? 90.0 : -90.0) - zeta};  // zeta = foot direction - theta
    return true;
  }
  return false;
}

bool draw_from_landmark(const LandmarkReadingD& r, const FilterParams& params, int attempts, Rng* rng, PoseD* out) {
  const Landmark& l = kLandmarks[r.landmark];
  const double sd = landmark_sd(r.distance, params), sb = params.landmark_bearing_sd_deg_q16 / kQ16;
  // The half circle towards the field less the ends that a distance within 4
  // sds cannot put inside it (localization.hpp's draw_kernel::landmark_arc),
  // in the frame mirrored so that the landmark is at x >= 0, y > 0: -180 .. 0
  // deg less acos(m / r_min) at an end m from the landmark. sigma_d on the
  // core's grid here (rounded to 1/16 mm, landmark_kernel::distance_sd): near
  // a cut's end the arc moves fast with the distance.
  const double sd_grid = std::max(std::floor((r.distance * 16 * params.landmark_distance_sd + 32768) / 65536),
                                  static_cast<double>(params.landmark_distance_sd_min)) / 16;
  const double r_min = std::min(r.distance - 4 * sd_grid, kPoseLimitMm), lx = std::fabs(l.x / kQ16);
  const double to_end[2] = {1400.0 + lx, 1400.0 - lx};
  double cut[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    if (to_end[k] < r_min) cut[k] = deg(std::acos(to_end[k] / r_min));
  }
  double start = -180.0 + cut[0];
  const double span = 180.0 - cut[0] - cut[1];
  if (l.x < 0) start = 180.0 - start - span;
  if (l.y < 0) start = -start - span;
  for (int a = 0; a < attempts; ++a) {
    const double from_landmark = start + rng_next(rng) / kTwo32 * span;
    const StepNoise n = step_noise(rng);  // n_x for the distance, n_y for the bearing
    const double d = clamp(r.distance + n.n_x / 4096.0 * sd, 0.0, kLandmarkDrawReachMm);  // beyond: outside the field
    const double bearing = r.bearing + n.n_y / 4096.0 * sb;
    // On predict's grid, rounded to 1/16 mm.
    const GridSinCosD g = grid_sincos(from_landmark);
    const double x = l.x / kQ16 + round_half_up(d * kQ4 * g.cos / 4096.0) / kQ4;
    const double y = l.y / kQ16 + round_half_up(d * kQ4 * g.sin / 4096.0) / kQ4;
    if (!inside_field(x, y)) continue;
    *out = PoseD{x, y, from_landmark + 180.0 - bearing};  // the landmark at theta + bearing
    return true;
  }
  return false;
}

}  // namespace ref
}  // namespace turf
