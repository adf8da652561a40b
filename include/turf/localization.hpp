// turf: Sensor Resetting Localization (thesis ch. 4; Lenser & Veloso, ICRA
// 2000) with a fixed pool of kParticleCount particles.
//
//   init (uniform over the field, or Gaussian around a pose)
//   each step: predict (the step's odometry + gait noise)
//              for each observation: weigh (wall/line eq. 4.3.7-4.3.18, or a
//                landmark) -> normalize (eq. 4.2.2) -> re-place (systematic
//                resampling) -> reset (samples drawn from the observation)
//   estimate: the weighted mean pose and its spread
//
// Everything is integer arithmetic over the caller's ParticleFilter (place it
// in static storage); the one source of randomness is the filter's own
// generator, seeded by the caller, so a run is the same bits on every ISA.
// Every assumed figure, format and range: docs/localization.md.
#ifndef TURF_LOCALIZATION_HPP
#define TURF_LOCALIZATION_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/field.hpp"
#include "turf/fixed.hpp"
#include "turf/lines.hpp"
#include "turf/status.hpp"

namespace turf {

// ------------------------------------------------------------------ formats

// The thesis's sample count (sec. 4.2).
constexpr int kParticleCount = 400;

// A pose in Sigma_field: position in mm_q4; theta the direction of the
// robot's forward axis (its y axis), counter-clockwise from the field's x
// axis, so that eq. 4.3.5 holds: the robot's forward axis is (cos theta,
// sin theta) and its right (x) axis (sin theta, -cos theta).
struct Pose {
  mm_q4 x, y;
  Angle theta;
};
// Positions are kept within +-kPoseLimit in x and y (100 m: a particle that
// walks off is clamped there, so that no product can overflow). A position
// beyond it (only a caller can write one) is read as at the limit by every step.
constexpr mm_q4 kPoseLimit = 100000 * kMmOne;
constexpr mm_q4 clamp_to_pose_limit(mm_q4 v) noexcept {
  return v < -kPoseLimit ? -kPoseLimit : v > kPoseLimit ? kPoseLimit : v;
}

// Particle weights: non-negative integers of which only the ratios matter.
// Every step but a reset keeps their sum at most kWeightTotal. A reset gives
// each re-placed sample the mean weight, which can raise the sum up to twice
// (readings no particle explains, one after another, can take it past 2^32;
// a weigh then shifts every weight alike to bring it below).
// normalize_weights brings it to within 2 kParticleCount below kWeightTotal.
using weight_q31 = std::uint32_t;
constexpr weight_q31 kWeightTotal = 0x80000000u;

// Likelihoods P(s | pose): the probability density of the reading in
// 1 / (mm * deg), times 2^31 (eq. 4.3.14's 1 / (2 pi s_l s_z) exp(...);
// for a landmark, distance in mm and bearing in deg). At most 2^24 (the
// densest reading, sigma_lambda = 10.25 mm and sigma_zeta = 3.40 deg, is
// 4.57e-3 / (mm deg) = 9.8e6 in this format).
using likelihood_q31 = std::uint32_t;

// ------------------------------------------------------------------ randomness

// xoshiro128++ (Blackman & Vigna): 128 bits of state, 32-bit outputs, only
// shifts, rotations and additions. Seeded through splitmix32 so that any
// 32-bit seed (0 included) gives a good state. Every draw below takes a
// null generator and gives 0 (rng_seed then does nothing).
struct Rng {
  std::uint32_t s[4];
};
void rng_seed(std::uint32_t seed, Rng* rng) noexcept;
std::uint32_t rng_next(Rng* rng) noexcept;
// Uniform in [0, n): the high word of one output times n (one multiply, no
// division; the bias is below n / 2^32). n = 0 gives 0.
std::uint32_t rng_below(Rng* rng, std::uint32_t n) noexcept;

// A standard normal deviate in q12 (1.0 = 4096), by the inverse of the normal
// CDF: one output's top bit is the sign, its next 9 bits pick one of 512
// bins of the half-distribution (kGaussQuantiles), its next 16 bits a point
// between the bin's two quantiles, linearly. |value| <= 3.49 (the last bin
// ends at the 0.99976 quantile); the variance is 0.9991 (docs/localization.md).
using q12 = std::int32_t;
constexpr int kQ12Shift = 12;
q12 gauss_q12(Rng* rng) noexcept;

// ------------------------------------------------------------------ the filter

struct Particle {
  Pose pose;
  weight_q31 weight;
};

// Which samples a poor reading re-places (sec. 4.2).
enum class ResetRule : std::uint8_t {
  thesis,  // only when every weight is zero: all samples from the reading
  lenser,  // when the mean likelihood is below the threshold, N (1 - mean / threshold) samples
  never,   // none: a reading that no particle could have made is dropped (the weights stand)
};

// The filter's parameters; the thesis gives none of these figures
// (docs/localization.md says where each comes from).
struct FilterParams {
  // Gait noise added to each step's odometry (predict): the translation's sd
  // is translation_noise times the step's length, in dx and in dy alike; the
  // rotation's sd is rotation_noise_deg_q16 a step plus rotation_per_turn
  // times |dtheta|.
  uq16 translation_noise;            // 0.10: 10 % of the step's length
  std::int32_t rotation_noise_deg_q16;  // 2 deg a step
  uq16 rotation_per_turn;            // 0.10 of the step's turn
  // Landmark reading noise (weigh_landmark): bearing sd (1 .. 90 deg),
  // distance sd as a share of the distance (0 .. 1], and a floor for the
  // distance's sd (20 .. 1000 mm).
  std::int32_t landmark_bearing_sd_deg_q16;  // 2 deg
  uq16 landmark_distance_sd;                 // 0.05: 5 % of the distance
  mm_q4 landmark_distance_sd_min;            // 20 mm
  // Reset, after a landmark reading (and after a wall/line reading: line_reset).
  ResetRule reset;
  // Lenser's threshold, as a share of the reading's best possible
  // likelihood (the density at the peak of its best candidate): 0.01.
  uq16 reset_threshold;
  // How many times a sample drawn from a reading may fall outside the field
  // before that sample is given up (kept as it was).
  std::int32_t draw_attempts;  // 8
  // srl_step re-places after a reading only when the effective sample size
  // (sum w)^2 / sum w^2 is below this share of kParticleCount: 0.5. 1.0
  // (65536) re-places after every reading, as the thesis does.
  uq16 replace_below_ess;
  // The translation's sd is at least this, even for a step that stands
  // still (a standing robot's body still sways; without it a cloud that
  // does not move collapses onto one sample): 2 mm. 0 .. 100 mm.
  mm_q4 translation_noise_min;
  // The reset after a wall/line reading: never by default. A line's reading
  // places a robot anywhere along three (or eleven) lines, so samples drawn
  // from it can land on the wrong one (thesis sec. 6.3's line confusion);
  // never keeps the samples, the best of the three rules in the closed loop
  // (docs/experiments.md, "Line confusion": 31 mm against 411 mm for lenser).
  ResetRule line_reset;
  // The wall/line likelihood's sigma_zeta is eq. 4.3.13's times this (1.0 ..
  // 4.0; 1.0 is the thesis's): 1.8, measured in the closed loop, where the
  // frames' zeta errors beyond 600 mm are 1.4-1.9 times eq. 4.3.13's
  // (docs/experiments.md, "The angle noise of the filter").
  uq16 line_zeta_sd_scale;
};
extern const FilterParams kDefaultFilterParams;

struct ParticleFilter {
  Particle particles[kParticleCount];
  Rng rng;
  FilterParams params;
  std::int32_t resets;  // samples re-placed from readings since init
};

// Scratch of the steps that need it (weigh, re-place): the caller owns it.
// Its contents between steps mean nothing.
struct FilterWorkspace {
  likelihood_q31 likelihood[kParticleCount];
  Pose poses[kParticleCount];
};

// Statuses of every step: invalid_argument (a null pointer, a parameter out
// of its range: docs/localization.md), and where said below. A step that
// fails changes nothing.
Status check_filter_params(const FilterParams& params) noexcept;

// ------------------------------------------------------------------ init

// The field the samples live in: |x| <= 1400, |y| <= 900, |x| + |y| <= 2000
// (the walls and the cut corners, field.hpp).
bool inside_field(mm_q4 x, mm_q4 y) noexcept;

// All samples uniform over the field (x, y by rejection, theta uniform),
// weights equal; the generator seeded with `seed`.
Status init_uniform(std::uint32_t seed, const FilterParams& params, ParticleFilter* filter) noexcept;

// All samples Gaussian around `mean`: sd `sd_mm` in x and in y, `sd_theta`
// in theta (the thesis's start: 100 mm, 10 deg); weights equal. Samples are
// not confined to the field. sd_mm and sd_theta_deg_q16 >= 0 and <= 2000 mm,
// 180 deg; |mean.x|, |mean.y| <= 10 m.
Status init_gaussian(std::uint32_t seed, const FilterParams& params, Pose mean, mm_q4 sd_mm,
                     std::int32_t sd_theta_deg_q16, ParticleFilter* filter) noexcept;

// ------------------------------------------------------------------ predict

// One walking step's odometry in the robot frame (the thesis's convention):
// dx to the robot's right, dy forward, dtheta counter-clockwise, applied as
// "move, then turn". |dx|, |dy| <= 1000 mm, |dtheta| <= 180 deg.
struct Odometry {
  mm_q4 dx, dy;
  Angle dtheta;
};
// The range above, which predict, srl_step and process_frame refuse to leave.
constexpr bool odometry_in_range(const Odometry& o) noexcept {
  return o.dx >= -1000 * kMmOne && o.dx <= 1000 * kMmOne && o.dy >= -1000 * kMmOne && o.dy <= 1000 * kMmOne;
}

// The spread of one step's gait noise (FilterParams): the translation's sd
// s_t = max(round(translation_noise * |(dx, dy)|), translation_noise_min)
// (mm_q4; |.| by isqrt64, truncated) and the rotation's sd s_r =
// rotation_noise + round(rotation_per_turn * |dtheta|) (binary angle units).
struct StepSpread {
  mm_q4 translation_sd;
  std::uint32_t rotation_sd_bam;
};
StepSpread step_spread(const Odometry& odometry, const FilterParams& params) noexcept;

// The gait noise of one particle's step (standard normal deviates, q12).
struct StepNoise {
  q12 n_x, n_y, n_theta;
};

// Predict's gait noise for one particle, from one generator output: its
// bits 22..31, 12..21 and 2..11 are n_x, n_y and n_theta, each a sign (the
// field's top bit) and one of gauss_q12's 512 bins, read as the midpoint of
// the bin's two quantiles (rounded half up): 1,024 values, variance 0.9991
// as gauss_q12's, |value| <= 3.29 (docs/localization.md says why the motion
// noise needs no finer deviate).
StepNoise step_noise(Rng* rng) noexcept;

// Eq. 4.3.5 read backwards, "move, then turn": with the noisy odometry
//   dx' = dx + round(n_x s_t / 4096), dy' = dy + round(n_y s_t / 4096),
//   dtheta' = dtheta + 16 n_theta round(s_r / 2^16) (s_r to 2^-16 turn),
// x' = x + round((dx' s + dy' c) / 4096), y' = y + round((dy' s - dx' c) /
// 4096), theta' = theta + dtheta', with s and c the sine and cosine of theta
// rounded to the nearest of 2,048 directions a turn (ties up), in q12
// (rounded to nearest from kSinTable): 32-bit products only, and an error of
// at most 0.18 % of the step's length plus half a unit (docs/localization.md
// argues it against the gait noise's 10 %). x' and y' are
// clamped to +-kPoseLimit. Public so that a test and the reference can move
// one particle with known noise. Any input is taken: a position beyond
// kPoseLimit starts at it, the odometry is clamped to predict's +-1000 mm,
// the deviates to +-3.5 sd (14336), s_t to [0, 2^16).
Pose move_particle(Pose pose, const Odometry& odometry, const StepNoise& noise, const StepSpread& spread) noexcept;

// Every particle moved by `odometry` with noise from the filter's generator
// (one step_noise a particle).
Status predict(const Odometry& odometry, ParticleFilter* filter) noexcept;

// ------------------------------------------------------------------ weigh

// A wall/line reading (sec. 4.3): its kind (the candidates: the 8 walls, the
// 3 painted lines, or all 11), lambda >= 0 (< 2^31 q4) and zeta.
struct LineReading {
  LineKind kind;
  mm_q4 lambda;
  Angle zeta;
};

// A landmark reading: kLandmarks[landmark], the distance from the robot's
// origin to the landmark's axis (> 0) and its bearing, counter-clockwise
// from the forward axis like zeta.
struct LandmarkReading {
  std::int32_t landmark;
  mm_q4 distance;
  Angle bearing;
};

// The factors of eq. 4.3.14 for a candidate at distance lambda_j from a
// reading at lambda: sigma_lambda of eq. 4.3.12 at lambda_j, from the table
// kLineNoise (every 16 mm from 0 to 4096 mm, interpolated linearly; clamped
// beyond), and sigma_zeta of eq. 4.3.13 at the read lambda (clamped to [0,
// kLineNoiseLimit]) times zeta_sd_scale (FilterParams::line_zeta_sd_scale,
// clamped to [1, 4]), computed once a reading (the thesis takes it at
// lambda_j: docs/localization.md, "The angle noise at the read distance"):
// 1 / (sqrt 2 sigma_lambda) per q4 mm in q30, 1 / (sqrt 2 sigma_zeta) per
// 2^-20 turn in q30, and 1 / (2 pi sigma_lambda sigma_zeta) as a
// likelihood_q31. A negative distance is taken as 0.
constexpr mm_q4 kLineNoiseLimit = 4096 * 16;
struct LineNoise {
  std::uint32_t inv_lambda_q30;
  std::uint32_t inv_zeta_q30;
  likelihood_q31 peak;
};
LineNoise line_noise(mm_q4 lambda_j, mm_q4 lambda, uq16 zeta_sd_scale) noexcept;

// P(reading | pose) by eq. 4.3.7-4.3.18: for each candidate line j of the
// reading's kind, lambda_j (the distance from the pose to line j) and zeta_j
// (the direction of its foot of perpendicular, counter-clockwise from the
// forward axis), p_j of eq. 4.3.14 with line_noise(lambda_j, lambda,
// params.line_zeta_sd_scale) and zeta - zeta_j wrapped to (-180, 180] (the
// spec NOTE), averaged over the candidates. A candidate whose exponent is 16
// or more (beyond 5.66 sd in one coordinate) contributes 0.
// Statuses: invalid_argument (a null pointer, lambda < 0, a kind with no
// name, parameters check_filter_params refuses).
Status line_likelihood(const Pose& pose, const LineReading& reading, const FilterParams& params,
                       likelihood_q31* out) noexcept;

// The same for a landmark: where the reading puts the landmark seen from the
// pose (the read distance along theta + bearing) against where it is, along
// that direction with the distance sd (FilterParams, at the read distance)
// and across it with the read distance times the bearing sd, each Gaussian
// (docs/localization.md). Statuses: invalid_argument (also an unknown
// landmark, distance <= 0).
Status landmark_likelihood(const Pose& pose, const LandmarkReading& reading, const FilterParams& params,
                           likelihood_q31* out) noexcept;

// What a weigh did.
struct WeighResult {
  likelihood_q31 mean;  // sum(w_i L_i) / sum(w_i): the weighted mean likelihood
  likelihood_q31 best;  // the reading's best possible likelihood (Lenser's threshold is a share of it)
  std::int32_t nonzero;  // particles with a likelihood above 0
};

// Eq. 4.2.1 for every particle: w_i <- w_i L_i, then rescaled by a power of
// two so that the products' sum has its top bit at 2^30: each product shifted
// down loses its fraction, so the weights sum into [2^30 - kParticleCount,
// 2^31) (fuzz finding 18, docs/reliability.md). When every product is 0
// the weights are left as they were and result->nonzero is 0: the reset
// decides. The weights need not be normalized before.
Status weigh_line(const LineReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                  WeighResult* result) noexcept;
Status weigh_landmark(const LandmarkReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                      WeighResult* result) noexcept;

// ------------------------------------------------------------------ normalize, re-place

// Eq. 4.2.2: every weight scaled so that they sum to kWeightTotal (to within
// 2 kParticleCount, from below). Status domain_error when they sum to 0
// (nothing changed).
Status normalize_weights(ParticleFilter* filter) noexcept;

// Systematic (low-variance) resampling: kParticleCount equally spaced
// pointers into the cumulative weights, from one random offset; samples of
// near-zero weight are dropped, heavy ones copied as often as their weight
// says. Exactly: with W the weights' sum and C_i the cumulative sums (both
// of the weights shifted right until W < 2^32, if it is not), r = floor(u W /
// 2^32) for one generator output u, the k-th new sample is a copy of the
// first particle i with N C_i > r + k W. The new samples are in the order of
// their parents and have equal weights. domain_error when the weights sum to
// 0 (nothing changed).
Status replace_particles(ParticleFilter* filter, FilterWorkspace* workspace) noexcept;

// (sum w)^2 / sum w^2 of the weights shifted right by 16 (those below 2^16,
// 1/32768 of a normalized sum, count as 0), floor; 0 when they are all 0.
// Between 1 (one sample carries everything) and kParticleCount (equal weights).
std::int32_t effective_sample_size(const ParticleFilter& filter) noexcept;

// srl_step's re-placement rule: true when the effective sample size is below
// params.replace_below_ess of kParticleCount, or always when that share is 1.0
// (the thesis's rule).
bool needs_replacement(const ParticleFilter& filter) noexcept;

// ------------------------------------------------------------------ drawing from a reading

// One pose consistent with a wall/line reading: a candidate line of its kind
// (uniformly), a point on the part of it inside the field (uniformly), lambda
// and zeta with the noise of eq. 4.3.12-4.3.13 added, the robot at that
// distance on the field's side of a wall (either side of a painted line), the
// heading that makes the reading's zeta. `attempts` is 1 .. kMaxDrawAttempts
// (FilterParams::draw_attempts' range), so that a call's time is bounded.
// Statuses: out_of_range when `attempts` draws all fell outside the field
// (*out unchanged), invalid_argument (also attempts out of range).
constexpr std::int32_t kMaxDrawAttempts = 64;
Status draw_from_line(const LineReading& reading, std::int32_t attempts, Rng* rng, Pose* out) noexcept;

// One pose consistent with a landmark reading: on the circle of the read
// distance (with its noise) around the landmark, at an angle uniform over the
// half circle towards the field (the landmarks stand beyond the touch lines)
// less the ends no drawn distance can put inside it (docs/localization.md),
// heading so that the bearing (with its noise) is read. Statuses as draw_from_line.
Status draw_from_landmark(const LandmarkReading& reading, const FilterParams& params, std::int32_t attempts,
                          Rng* rng, Pose* out) noexcept;

// The reset after a weigh (sec. 4.2): by params.reset (a landmark) or
// params.line_reset (a wall/line), the number n of samples to re-place
// (ResetRule::thesis: all when weigh found no particle with a likelihood;
// lenser: the same, and N - floor(N mean / threshold) when mean <
// threshold, with threshold = floor(best * reset_threshold / 2^16); never:
// none), then
// that many samples drawn from the reading, each with the mean weight, in
// the slots (s + floor(k N / n)) mod N, k = 0 .. n-1, for one s =
// rng_below(N) drawn first: spread evenly over the particles (which
// re-placement leaves in their parents' order) from a random start.
// out_replaced (may be null) gets the number actually re-placed.
Status reset_from_line(const LineReading& reading, const WeighResult& weigh, ParticleFilter* filter,
                       std::int32_t* out_replaced) noexcept;
Status reset_from_landmark(const LandmarkReading& reading, const WeighResult& weigh, ParticleFilter* filter,
                           std::int32_t* out_replaced) noexcept;

// ------------------------------------------------------------------ estimate

// The weighted mean position, the circular mean heading (atan2 of the
// weighted sums of cos and sin, taken on move_particle's grid: each heading
// at the nearest of 2,048 directions, q12, so that a cloud of one heading
// comes back within 0.1 deg of it), and the weighted standard deviations (of
// x, of y, and of theta's differences from its mean, wrapped). The thesis's
// stop rule reads mean x + sd x.
struct PoseEstimate {
  Pose mean;
  mm_q4 sd_x, sd_y;
  std::int32_t sd_theta_deg_q16;
};
// Statuses: domain_error (weights sum to 0, or the headings cancel exactly), invalid_argument.
Status estimate_pose(const ParticleFilter& filter, PoseEstimate* out) noexcept;

// ------------------------------------------------------------------ one step

// A step's readings: at most kMaxReadings of each.
constexpr int kMaxReadings = 4;
struct StepReadings {
  std::int32_t line_count;
  LineReading lines[kMaxReadings];
  std::int32_t landmark_count;
  LandmarkReading landmarks[kMaxReadings];
};

// The readings srl_step takes: counts in 0 .. kMaxReadings, every line
// reading of a named kind with lambda >= 0, every landmark of kLandmarks with
// a distance > 0. Statuses: ok, invalid_argument.
Status check_step_readings(const StepReadings& readings, const FilterParams& params) noexcept;

// predict, then for each reading (lines first, then landmarks) weigh, and
// unless no particle could have made the reading normalize, and re-place if
// the effective sample size is below replace_below_ess; then reset; then
// estimate. Readings or odometry out of range make the step
// fail (invalid_argument) before anything changes. A reading whose reset
// asked for samples but could draw none inside the field (e.g. lambda =
// 100 m: then no particle could have made it either, and nothing changes)
// is counted in `rejected`. The estimate's domain_error (weights summing to 0
// or headings cancelling exactly, never seen) comes after the step was taken.
struct StepResult {
  PoseEstimate estimate;
  std::int32_t replaced;  // samples re-placed from readings in this step
  std::int32_t rejected;  // readings whose reset drew no sample
};
Status srl_step(const Odometry& odometry, const StepReadings& readings, ParticleFilter* filter,
                FilterWorkspace* workspace, StepResult* out) noexcept;

}  // namespace turf

#endif  // TURF_LOCALIZATION_HPP
