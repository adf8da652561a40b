// The filter's start (localization.hpp): every sample uniform over the field,
// or Gaussian around a pose (the thesis's start, sec. 5.4: sd 100 mm, 10 deg).
#include <cstdint>

#include "turf/localization.hpp"

namespace turf {

namespace {

constexpr weight_q31 kEqualWeight = kWeightTotal / kParticleCount;
constexpr int kUniformAttempts = 64;  // each draw lands inside with p = 0.96

void start(std::uint32_t seed, const FilterParams& params, ParticleFilter* f) noexcept {
  rng_seed(seed, &f->rng);
  f->params = params;
  f->resets = 0;
  for (Particle& p : f->particles) p.weight = kEqualWeight;
}

// round(n * sd / 4096) for a q12 deviate: the deviate scaled to sd's units.
std::int64_t scaled(q12 n, std::int64_t sd) noexcept { return round_shift(n * sd, kQ12Shift); }

}  // namespace

Status init_uniform(std::uint32_t seed, const FilterParams& params, ParticleFilter* filter) noexcept {
  if (filter == nullptr || check_filter_params(params) != Status::ok) return Status::invalid_argument;
  start(seed, params, filter);
  constexpr std::uint32_t kWidth = 2 * 1400 * kMmOne + 1, kHeight = 2 * 900 * kMmOne + 1;
  for (Particle& p : filter->particles) {
    mm_q4 x = 0, y = 0;  // the field's centre if every attempt missed (p < 1e-89)
    for (int a = 0; a < kUniformAttempts; ++a) {
      const auto cx = static_cast<mm_q4>(rng_below(&filter->rng, kWidth)) - 1400 * kMmOne;
      const auto cy = static_cast<mm_q4>(rng_below(&filter->rng, kHeight)) - 900 * kMmOne;
      if (inside_field(cx, cy)) {
        x = cx;
        y = cy;
        break;
      }
    }
    p.pose = Pose{x, y, Angle{rng_next(&filter->rng)}};
  }
  return Status::ok;
}

Status init_gaussian(std::uint32_t seed, const FilterParams& params, Pose mean, mm_q4 sd_mm,
                     std::int32_t sd_theta_deg_q16, ParticleFilter* filter) noexcept {
  if (filter == nullptr || check_filter_params(params) != Status::ok || sd_mm < 0 || sd_mm > 2000 * kMmOne ||
      sd_theta_deg_q16 < 0 || sd_theta_deg_q16 > 180 * kQ16One || mean.x < -10000 * kMmOne ||
      mean.x > 10000 * kMmOne || mean.y < -10000 * kMmOne || mean.y > 10000 * kMmOne) {
    return Status::invalid_argument;
  }
  start(seed, params, filter);
  const std::int64_t sd_bam = angle_from_deg_q16(sd_theta_deg_q16).bam;  // 180 deg: 2^31
  for (Particle& p : filter->particles) {
    const q12 nx = gauss_q12(&filter->rng), ny = gauss_q12(&filter->rng), nt = gauss_q12(&filter->rng);
    // |n| < 3.5 * 4096 and sd <= 2000 mm: the offsets fit; the sums stay far inside int32.
    p.pose.x = mean.x + static_cast<mm_q4>(scaled(nx, sd_mm));
    p.pose.y = mean.y + static_cast<mm_q4>(scaled(ny, sd_mm));
    p.pose.theta = mean.theta + Angle{static_cast<std::uint32_t>(scaled(nt, sd_bam))};
  }
  return Status::ok;
}

}  // namespace turf
