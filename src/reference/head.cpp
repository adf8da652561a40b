#include "reference/head.hpp"

#include <algorithm>
#include <cmath>

#include "reference/camera_geometry.hpp"
#include "reference/localization_units.hpp"
#include "turf/field.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace ref {

using namespace detail;  // localization_units.hpp

namespace {

double rad(double deg) { return deg * (kPi / 180.0); }

// Positions as choose_head takes them: whole mm (floor) within +-32767.
double head_mm(double mm) { return clamp(std::floor(mm), -32767.0, 32767.0); }

// The cloud's mean and population moments (mm, mm^2; heading deg^2 about
// the first sample, wrapped).
struct CloudD {
  double mean_x, mean_y, xx, xy, yy, tt;
};

CloudD spread_of(const std::vector<PoseD>& s) {
  const double x0 = head_mm(s[0].x), y0 = head_mm(s[0].y);
  double sx = 0, sy = 0, st = 0, sxx = 0, sxy = 0, syy = 0, stt = 0;
  for (const PoseD& p : s) {
    const double dx = head_mm(p.x) - x0, dy = head_mm(p.y) - y0;
    const double dt = wrap_deg(p.theta - s[0].theta);
    sx += dx, sy += dy, st += dt, sxx += dx * dx, sxy += dx * dy, syy += dy * dy, stt += dt * dt;
  }
  const double n = static_cast<double>(s.size());
  return CloudD{x0 + sx / n, y0 + sy / n, sxx / n - (sx / n) * (sx / n), sxy / n - (sx / n) * (sy / n),
                 syy / n - (sy / n) * (sy / n), stt / n - (st / n) * (st / n)};
}

double along(const CloudD& s, double nx, double ny) {
  return std::max(0.0, nx * nx * s.xx + 2 * nx * ny * s.xy + ny * ny * s.yy);
}
double half_log2(double ratio) { return 0.5 * std::log2(1.0 + ratio); }

struct Ray {
  double cos, sin;
};
Ray ray_of(double deg) {
  const GridSinCosD g = grid_sincos(deg);
  return Ray{g.cos / 4096.0, g.sin / 4096.0};
}
double cross(const Ray& a, double x, double y) { return a.cos * y - a.sin * x; }

// Each feature's worth (bits) at the cloud mean's distance (head.hpp).
void worth_of(const CloudD& s, const FilterParams& params, double* line_worth, double* landmark_worth) {
  for (int f = 0; f < kFieldLineCount; ++f) {
    const double kappa = rad(deg_of(kFieldLines[f].kappa)), rho = kFieldLines[f].rho / kQ16;
    const double lambda = std::fabs(rho - (s.mean_y * std::cos(kappa) - s.mean_x * std::sin(kappa)));
    const double grid = 16.0 * std::min(std::floor(lambda / 16.0 + 0.5), double{kLineNoiseSteps});
    const LineSigmaD sigma = line_sigma(grid);
    const double sigma_zeta = sigma.zeta * params.line_zeta_sd_scale / kQ16;
    line_worth[f] = half_log2(along(s, -std::sin(kappa), std::cos(kappa)) / (sigma.lambda * sigma.lambda)) +
                    half_log2(s.tt / (sigma_zeta * sigma_zeta));
  }
  const double bearing_sd = params.landmark_bearing_sd_deg_q16 / kQ16, deg_per_rad = 180.0 / kPi;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const double dx = kLandmarks[l].x / kQ16 - s.mean_x, dy = kLandmarks[l].y / kQ16 - s.mean_y;
    const double r = std::hypot(dx, dy), d = clamp(r, 1.0, kLandmarkDrawReachMm);
    const double ux = r > 0 ? dx / r : 1.0, uy = r > 0 ? dy / r : 0.0;
    const double sd = std::max(d * params.landmark_distance_sd / kQ16, params.landmark_distance_sd_min / kQ4);
    const double across_deg2 = along(s, -uy, ux) / (d * d) * deg_per_rad * deg_per_rad;
    landmark_worth[l] =
        half_log2(along(s, ux, uy) / (sd * sd)) + half_log2((across_deg2 + s.tt) / (bearing_sd * bearing_sd));
  }
}

}  // namespace

HeadViewD from_core(const HeadView& v) {
  return HeadViewD{deg_of(v.bearing_right), deg_of(v.bearing_left), v.walls,
                   v.painted_lines,         v.landmarks,            v.line_near / kQ4,
                   v.line_far / kQ4,        v.landmark_near / kQ4,  v.landmark_far / kQ4};
}

bool make_head_view(const RobotConstants& robot, const CameraConstants& camera, CameraKind kind,
                    const HeadAngles& head, const LegHeights& legs, const HeadLooks& looks, HeadViewD* out) {
  Transform t{};
  if (camera_transform(robot, head, legs, &t) != Status::ok) return false;
  const double cy = (camera.height - 1) / 2.0, cx = (camera.width - 1) / 2.0;
  auto bearing = [&](double x_px) {
    double u = 0, v = 0;
    camera_ray(camera, kind, x_px, cy, &u, &v);
    // The horizontal direction of the plane through the lens and the column.
    double h[2];
    for (int i = 0; i < 2; ++i) h[i] = t.t[2][2] * (t.t[i][0] + t.t[i][1] * u) - (t.t[2][0] + t.t[2][1] * u) * t.t[i][2];
    return std::atan2(-h[0], h[1]) * 180.0 / kPi;
  };
  auto distance = [&](double y_px, double* d) {
    double x = 0, y = 0;
    if (ground_point(t, camera, kind, cx, y_px, &x, &y) != Status::ok) return false;
    *d = std::hypot(x, y);
    return true;
  };
  HeadViewD v{bearing(camera.width - 0.5), bearing(-0.5), false, false, looks.landmarks, 0, looks.line_far / kQ4,
              looks.landmark_near / kQ4, looks.landmark_far / kQ4};
  double top = 0;
  if (distance(-0.5, &top)) v.line_far = std::min(v.line_far, top);
  const bool floor_in_view = distance(camera.height - 0.5, &v.line_near) && v.line_near <= v.line_far;
  v.walls = looks.walls && floor_in_view;
  v.painted_lines = looks.painted_lines && floor_in_view;
  if (!floor_in_view) v.line_near = v.line_far;
  *out = v;
  return true;
}

std::vector<int> head_samples(const std::vector<std::uint32_t>& weights) {
  std::uint64_t total = 0;
  for (std::uint32_t w : weights) total += w;
  int shift = 0;
  while (total >> shift >= (std::uint64_t{1} << 32)) ++shift;
  std::uint64_t sum = 0, cumulative = 0;
  for (std::uint32_t w : weights) sum += w >> shift;
  std::vector<int> out;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    cumulative += weights[i] >> shift;
    while (out.size() < kHeadMomentSamples && cumulative > ((2 * out.size() + 1) * sum) / (2 * kHeadMomentSamples)) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

HeadScoresD choose_head(const std::vector<PoseD>& poses, const std::vector<std::uint32_t>& weights,
                        const FilterParams& params, const std::vector<HeadViewD>& views) {
  std::vector<PoseD> samples;
  for (int i : head_samples(weights)) samples.push_back(poses[static_cast<std::size_t>(i)]);
  const CloudD s = spread_of(samples);

  double line_worth[kFieldLineCount], landmark_worth[kLandmarkCount];
  worth_of(s, params, line_worth, landmark_worth);

  HeadScoresD out;
  out.score.assign(views.size(), 0.0);
  for (std::size_t j = 0; j < samples.size(); j += kHeadViewStride) {
    const PoseD& p = samples[j];
    const double x = head_mm(p.x), y = head_mm(p.y);
    for (std::size_t v = 0; v < views.size(); ++v) {
      const HeadViewD& view = views[v];
      const Ray right = ray_of(p.theta + view.bearing_right), left = ray_of(p.theta + view.bearing_left);
      double best = 0;
      const double width = view.bearing_left - view.bearing_right;
      for (int f = 0; f < kFieldLineCount; ++f) {
        if (!(kFieldLines[f].kind == FeatureKind::wall ? view.walls : view.painted_lines)) continue;
        const SrlLine& segment = kSrlLines.line[f];
        const double kappa_deg = deg_of(kFieldLines[f].kappa), kappa = rad(kappa_deg);
        const double c = std::cos(kappa), sn = std::sin(kappa);
        const double gap = kFieldLines[f].rho / kQ16 - (y * c - x * sn), lambda = std::fabs(gap);
        const double turn = gap >= 0 ? 1.0 : -1.0, w = x * c + y * sn;
        const double a = std::floor(segment.from_x / kQ4) * c + std::floor(segment.from_y / kQ4) * sn;
        const double b = std::floor(segment.to_x / kQ4) * c + std::floor(segment.to_y / kQ4) * sn;
        // The foot's bearing, counter-clockwise from the right edge, in [0, 360).
        const double foot = kappa_deg + (gap >= 0 ? 90.0 : -90.0) - p.theta;
        const double from_right = std::fmod(std::fmod(foot - view.bearing_right, 360.0) + 360.0, 360.0);
        const double to_right = 360.0 - from_right, to_left = from_right - width;
        const bool inside = from_right <= width;
        const double far_cos = std::cos(rad(inside ? std::max(from_right, width - from_right) : std::max(to_right, to_left)));
        if (far_cos > 0 && lambda < view.line_near * far_cos) continue;
        bool in_view = false;
        if (inside) {
          in_view = lambda <= view.line_far && w >= std::min(a, b) && w <= std::max(a, b);
        } else {
          const bool right_nearer = to_right < to_left;
          const double delta = rad(right_nearer ? to_right : to_left);
          const double offset = (right_nearer ? -turn : turn) * lambda * std::tan(delta);
          in_view = std::cos(delta) > 0 && lambda <= view.line_far * std::cos(delta) &&
                    w + offset >= std::min(a, b) && w + offset <= std::max(a, b);
        }
        if (in_view) best = std::max(best, line_worth[f]);
      }
      double gain = best;
      for (int l = 0; view.landmarks && l < kLandmarkCount; ++l) {
        const double dx = kLandmarks[l].x / kQ16 - x, dy = kLandmarks[l].y / kQ16 - y;
        const double d2 = dx * dx + dy * dy;
        if (cross(right, dx, dy) >= 0 && cross(left, dx, dy) <= 0 && d2 >= view.landmark_near * view.landmark_near &&
            d2 <= view.landmark_far * view.landmark_far) {
          gain += landmark_worth[l];
        }
      }
      out.score[v] += gain;
    }
  }
  for (std::size_t v = 1; v < views.size(); ++v) {
    if (out.score[v] > out.score[static_cast<std::size_t>(out.view)]) out.view = static_cast<int>(v);
  }
  return out;
}

}  // namespace ref
}  // namespace turf
