// The particle filter's assumed figures (localization.hpp; the thesis gives
// none: docs/localization.md says where each comes from) and their ranges.
#include "turf/localization.hpp"

namespace turf {

namespace {
constexpr bool known_rule(ResetRule r) noexcept {
  return r == ResetRule::thesis || r == ResetRule::lenser || r == ResetRule::never;
}
}  // namespace

constexpr FilterParams kDefaultFilterParams = {
    6554,              // translation_noise 0.10 (q16): 10 % of the step's length
    2 * kQ16One,       // rotation_noise: 2 deg a step
    6554,              // rotation_per_turn 0.10 (q16): 10 % of the step's turn
    2 * kQ16One,       // landmark bearing sd 2 deg (docs/localization.md: measured)
    3277,              // landmark distance sd 0.05 (q16): 5 % of the distance
    20 * kMmOne,       // landmark distance sd at least 20 mm
    ResetRule::lenser,
    655,               // Lenser's threshold: 0.01 (q16) of the reading's best likelihood
    8,                 // draw_attempts
    32768,             // replace_below_ess 0.5 (q16): re-place when fewer than 200 samples carry the weight
    2 * kMmOne,        // translation_noise_min: 2 mm
    ResetRule::never,  // line_reset: a wall/line reading re-places nothing (docs/experiments.md, "Line confusion")
    117965,            // line_zeta_sd_scale 1.8 (q16): measured (docs/experiments.md, "The angle noise of the filter")
};

Status check_filter_params(const FilterParams& p) noexcept {
  const bool ok = p.translation_noise <= kQ16One && p.rotation_noise_deg_q16 >= 0 &&
                  p.rotation_noise_deg_q16 <= 45 * kQ16One && p.rotation_per_turn <= kQ16One &&
                  p.landmark_bearing_sd_deg_q16 >= kQ16One && p.landmark_bearing_sd_deg_q16 <= 90 * kQ16One &&
                  p.landmark_distance_sd > 0 && p.landmark_distance_sd <= kQ16One &&
                  p.landmark_distance_sd_min >= 20 * kMmOne && p.landmark_distance_sd_min <= 1000 * kMmOne &&
                  known_rule(p.reset) && known_rule(p.line_reset) &&
                  p.reset_threshold <= kQ16One && p.draw_attempts >= 1 && p.draw_attempts <= kMaxDrawAttempts &&
                  p.replace_below_ess > 0 && p.replace_below_ess <= kQ16One && p.translation_noise_min >= 0 &&
                  p.translation_noise_min <= 100 * kMmOne && p.line_zeta_sd_scale >= kQ16One &&
                  p.line_zeta_sd_scale <= 4 * kQ16One;
  return ok ? Status::ok : Status::invalid_argument;
}

}  // namespace turf
