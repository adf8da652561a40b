// The reset (thesis sec. 4.2; Lenser & Veloso, ICRA 2000): after a weigh, how
// many samples a reading re-places, and those samples drawn from it.
#include <cstdint>

#include "draw_kernel.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "weight_update.hpp"

namespace turf {

namespace {

// The thesis: all when no particle could have made the reading. Lenser: N (1
// - mean / threshold) when the mean likelihood is below the threshold, a share
// of the reading's best likelihood (all when no particle could have made it).
// Never: none.
std::int32_t samples_to_replace(const WeighResult& w, ResetRule rule, const FilterParams& p) noexcept {
  if (rule == ResetRule::never) return 0;
  if (w.nonzero == 0) return kParticleCount;
  if (rule == ResetRule::thesis) return 0;
  const auto threshold = static_cast<std::uint32_t>((std::uint64_t{w.best} * p.reset_threshold) >> 16);
  if (w.mean >= threshold) return 0;
  // N mean / threshold < N: one division (udiv64_32: no 64-bit division on the target).
  std::uint32_t kept = 0;
  udiv64_32(std::uint64_t{w.mean} * kParticleCount, threshold, &kept, nullptr);
  return kParticleCount - static_cast<std::int32_t>(kept);
}

// What a reset draws from: one of the two readings' prepared draws.
struct Draws {
  const draw_kernel::LineDraw* line;  // or, when null, the landmark's
  const draw_kernel::LandmarkDraw* landmark;
};

// Draw `n` samples into the slots (s + floor(k N / n)) mod N from a random
// s, each with the mean weight; a slot whose every draw fell outside the
// field keeps its sample. One copy for both kinds of reading (code room).
Status replace_spread(std::int32_t n, const Draws& draws, ParticleFilter* f, std::int32_t* out_replaced) noexcept {
  if (out_replaced != nullptr) *out_replaced = 0;
  if (n == 0) return Status::ok;  // the usual case (ResetRule::never): no pass over the weights
  const std::uint64_t total = weight_update::weight_sum(*f);  // < 400 * 2^32
  std::uint32_t mean_weight = kWeightTotal / kParticleCount;
  if (total != 0) udiv64_32(total, kParticleCount, &mean_weight, nullptr);
  const std::uint32_t start = n > 0 ? rng_below(&f->rng, kParticleCount) : 0;
  const std::int32_t attempts = f->params.draw_attempts;
  std::int32_t replaced = 0;
  for (std::int32_t k = 0; k < n; ++k) {
    // floor(k N / n) < N grows with k: n distinct slots.
    const std::uint32_t slot = (start + static_cast<std::uint32_t>(k * kParticleCount / n)) % kParticleCount;
    Pose pose{};
    const Status drawn = draws.line != nullptr ? draw_kernel::draw_line(*draws.line, attempts, &f->rng, &pose)
                                               : draw_kernel::draw_landmark(*draws.landmark, attempts, &f->rng, &pose);
    if (drawn != Status::ok) continue;
    f->particles[slot].pose = pose;
    f->particles[slot].weight = mean_weight;
    ++replaced;
  }
  f->resets += replaced;
  if (out_replaced != nullptr) *out_replaced = replaced;
  return n > 0 && replaced == 0 ? Status::out_of_range : Status::ok;
}

}  // namespace

Status reset_from_line(const LineReading& reading, const WeighResult& weigh, ParticleFilter* filter,
                       std::int32_t* out_replaced) noexcept {
  if (filter == nullptr || reading.lambda < 0 || check_filter_params(filter->params) != Status::ok) {
    return Status::invalid_argument;
  }
  draw_kernel::LineDraw draw{};  // the candidates and sigmas once, not once a sample
  if (!draw_kernel::prepare_line(reading, &draw)) return Status::invalid_argument;
  return replace_spread(samples_to_replace(weigh, filter->params.line_reset, filter->params), Draws{&draw, nullptr},
                       filter, out_replaced);
}

Status reset_from_landmark(const LandmarkReading& reading, const WeighResult& weigh, ParticleFilter* filter,
                           std::int32_t* out_replaced) noexcept {
  if (filter == nullptr || check_filter_params(filter->params) != Status::ok) return Status::invalid_argument;
  draw_kernel::LandmarkDraw draw;  // filled by prepare_landmark (no zero-fill: no memset in the core)
  if (!draw_kernel::prepare_landmark(reading, filter->params, &draw)) return Status::invalid_argument;
  return replace_spread(samples_to_replace(weigh, filter->params.reset, filter->params), Draws{nullptr, &draw},
                       filter, out_replaced);
}

}  // namespace turf
