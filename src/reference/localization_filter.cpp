// The whole filter in double (localization.hpp: Filter, init_uniform,
// init_gaussian, predict, srl_step), built on the stages of localization.cpp.
#include "reference/localization.hpp"

#include <cmath>

#include "reference/localization_units.hpp"

namespace turf {
namespace ref {

using namespace detail;  // localization_units.hpp

namespace {

void start(std::uint32_t seed, const FilterParams& params, Filter* f) {
  rng_seed(seed, &f->rng);
  f->params = params;
  f->resets = 0;
  f->poses.assign(kN, PoseD{0, 0, 0});
  f->weights.assign(kN, 1.0 / static_cast<double>(kN));
}

// The samples a reading re-places (localization.hpp: reset_from_line).
int samples_to_replace(const WeighD& w, double best, ResetRule rule, const FilterParams& p) {
  if (rule == ResetRule::never) return 0;
  if (w.nonzero == 0) return kParticleCount;
  if (rule == ResetRule::thesis) return 0;
  const double threshold = p.reset_threshold / kQ16 * best;
  if (w.mean >= threshold) return 0;
  return kParticleCount - static_cast<int>(std::floor(kParticleCount * w.mean / threshold));
}

// The reset's slots (localization.hpp: reset_from_line): (s + floor(k N /
// n)) mod N from one s = floor(u N / 2^32) (rng_below's rule), drawn before the samples.
template <typename Draw>
void replace_spread(int n, Draw draw, Filter* f, StepResultD* result) {
  double total = 0;
  for (const double w : f->weights) total += w;
  const double mean_weight = total / static_cast<double>(kN);
  const std::size_t start =
      n > 0 ? static_cast<std::size_t>(std::floor(rng_next(&f->rng) * static_cast<double>(kN) / kTwo32)) : 0;
  int replaced = 0;
  for (int k = 0; k < n; ++k) {
    const std::size_t slot = (start + static_cast<std::size_t>(k * kParticleCount / n)) % kN;
    PoseD p{0, 0, 0};
    if (!draw(&p)) continue;
    f->poses[slot] = p;
    f->weights[slot] = mean_weight;
    ++replaced;
  }
  f->resets += replaced;
  result->replaced += replaced;
  if (n > 0 && replaced == 0) ++result->rejected;
}

// Weigh, normalize and re-place unless every product is 0.
WeighD update(const std::vector<double>& likelihoods, Filter* f) {
  const WeighD w = weigh(f->weights, likelihoods, 1.0);
  if (w.nonzero == 0) return w;
  f->weights = w.weights;
  // Re-place only when the effective sample size (sum w)^2 / sum w^2 is below
  // the parameter's share of N (always at 1.0, the thesis's rule).
  double sum = 0, squares = 0;
  for (const double v : w.weights) {
    sum += v;
    squares += v * v;
  }
  if (f->params.replace_below_ess < kQ16One &&
      sum * sum / squares >= std::floor(f->params.replace_below_ess * static_cast<double>(kN) / kQ16)) {
    return w;
  }
  const std::vector<int> idx = resample_indices(w.weights, rng_next(&f->rng));
  std::vector<PoseD> poses(kN);
  for (std::size_t k = 0; k < kN; ++k) poses[k] = f->poses[static_cast<std::size_t>(idx[k])];
  f->poses = poses;
  f->weights.assign(kN, 1.0 / static_cast<double>(kN));
  return w;
}

}  // namespace

void init_uniform(std::uint32_t seed, const FilterParams& params, Filter* f) {
  start(seed, params, f);
  // The core's draws on its grid (rng_below's rule): the same samples, exactly.
  constexpr double kWidth = 2 * 1400 * 16 + 1, kHeight = 2 * 900 * 16 + 1;
  for (PoseD& p : f->poses) {
    double x = 0, y = 0;
    for (int a = 0; a < 64; ++a) {
      const double cx = std::floor(rng_next(&f->rng) * kWidth / kTwo32) / kQ4 - 1400.0;
      const double cy = std::floor(rng_next(&f->rng) * kHeight / kTwo32) / kQ4 - 900.0;
      if (inside_field(cx, cy)) {
        x = cx;
        y = cy;
        break;
      }
    }
    p = PoseD{x, y, deg_of(Angle{rng_next(&f->rng)})};
  }
}

void init_gaussian(std::uint32_t seed, const FilterParams& params, const PoseD& mean, double sd_mm, double sd_deg,
                   Filter* f) {
  start(seed, params, f);
  for (PoseD& p : f->poses) {
    const double nx = gauss(&f->rng), ny = gauss(&f->rng), nt = gauss(&f->rng);
    p = PoseD{mean.x + nx * sd_mm, mean.y + ny * sd_mm, mean.theta + nt * sd_deg};
  }
}

void predict(const Odometry& odometry, Filter* f) {
  const SpreadD spread = ref::step_spread(odometry, f->params);
  const OdometryD o = from_core(odometry);
  for (PoseD& p : f->poses) {
    const StepNoise n = step_noise(&f->rng);  // the core's deviates, the same stream
    p = move(p, noisy_odometry(o, n.n_x / 4096.0, n.n_y / 4096.0, n.n_theta / 4096.0, spread));
    p.x = clamp(p.x, -kPoseLimitMm, kPoseLimitMm);
    p.y = clamp(p.y, -kPoseLimitMm, kPoseLimitMm);
  }
}

StepResultD srl_step(const Odometry& odometry, const std::vector<LineReadingD>& lines,
                     const std::vector<LandmarkReadingD>& landmarks, Filter* f) {
  StepResultD result{EstimateD{false, PoseD{0, 0, 0}, 0, 0, 0}, 0, 0};
  predict(odometry, f);
  std::vector<double> l(kN);
  for (const LineReadingD& r : lines) {
    for (std::size_t i = 0; i < kN; ++i) l[i] = line_likelihood(f->poses[i], r, f->params, Cutoff::exponent16, f->zeta_at);
    const WeighD w = update(l, f);
    const int attempts = f->params.draw_attempts;
    replace_spread(samples_to_replace(w, line_best(r, f->params), f->params.line_reset, f->params),
                  [&](PoseD* p) { return draw_from_line(r, attempts, &f->rng, p); }, f, &result);
  }
  for (const LandmarkReadingD& r : landmarks) {
    for (std::size_t i = 0; i < kN; ++i) l[i] = landmark_likelihood(f->poses[i], r, f->params, Cutoff::exponent16);
    const WeighD w = update(l, f);
    const int attempts = f->params.draw_attempts;
    replace_spread(samples_to_replace(w, landmark_best(r, f->params), f->params.reset, f->params),
                  [&](PoseD* p) { return draw_from_landmark(r, f->params, attempts, &f->rng, p); }, f, &result);
  }
  result.estimate = estimate(f->poses, f->weights);
  return result;
}

}  // namespace ref
}  // namespace turf
