// The double-precision reference of Sensor Resetting Localization (thesis
// ch. 4; include/turf/localization.hpp), written straight from the
// equations in double with libm: eq. 4.3.5 ("move, then turn"), eq.
// 4.3.7-4.3.18 with the noise model 4.3.12-4.3.13 computed from its printed
// coefficients (no tables), the landmark model of localization.hpp, eq.
// 4.2.1-4.2.2, systematic resampling, weighted means and spreads. It shares
// declared data with the core (the constants and enums of localization.hpp,
// kFieldLines, kLandmarks, FilterParams, the documented rounding rule) and
// the generator's outputs as inputs (rng_next, gauss_q12, step_noise: the one source of
// randomness both filters draw from, in the same order), never code.
//
// Units: positions in mm, angles in degrees (any range; every difference of
// angles is wrapped to (-180, 180]), likelihoods as densities in 1 / (mm deg)
// (times kLikelihoodScale for the core's likelihood_q31).
//
// Two uses:
//  - stage by stage (tests/test_localization_differential*.cpp): each
//    function takes the input the core's stage got, converted exactly
//    (from_core), so that differences do not cascade;
//  - whole (Filter, srl_step): a filter in double from the same seed and
//    readings, for the end-to-end comparison of the estimates.
#ifndef TURF_REFERENCE_LOCALIZATION_HPP
#define TURF_REFERENCE_LOCALIZATION_HPP

#include <cstdint>
#include <vector>

#include "turf/localization.hpp"

namespace turf {
namespace ref {

constexpr double kLikelihoodScale = 2147483648.0;  // likelihood_q31 units per 1 / (mm deg)

// ------------------------------------------------------------------ formats, exactly

struct PoseD {
  double x, y;   // mm
  double theta;  // deg: the forward axis, counter-clockwise from the field's x axis
};
struct OdometryD {
  double dx, dy;  // mm: to the right, forward
  double dtheta;  // deg, counter-clockwise
};
struct LineReadingD {
  LineKind kind;
  double lambda;  // mm
  double zeta;    // deg
};
struct LandmarkReadingD {
  int landmark;     // kLandmarks
  double distance;  // mm
  double bearing;   // deg
};

// Exact conversions (every mm_q4 and every Angle is a double exactly).
double deg_of(Angle a);       // [-180, 180)
double wrap_deg(double deg);  // to (-180, 180]
PoseD from_core(const Pose& p);
OdometryD from_core(const Odometry& o);
LineReadingD from_core(const LineReading& r);
LandmarkReadingD from_core(const LandmarkReading& r);
// The binary angle units of an exact deg_of value, modulo 2^32.
std::uint32_t bam_of(double deg);

// ------------------------------------------------------------------ predict (sec. 4.2, eq. 4.3.5)

// The gait noise's spread for a step (FilterParams' model, exactly): sd of
// the translation translation_noise * |(dx, dy)| (mm, |.| exact), sd of the
// rotation rotation_noise + rotation_per_turn * |dtheta| (deg).
struct SpreadD {
  double length_mm;  // |(dx, dy)|
  double translation_mm;
  double rotation_deg;
};
SpreadD step_spread(const Odometry& odometry, const FilterParams& params);

// The noisy odometry of one particle as localization.hpp documents it (given
// the core's deviates and the core's integer spread): dx + round(n_x s_t /
// 4096) on the 1/16 mm grid, likewise dy, dtheta + 16 n_theta round(s_r /
// 2^16) in binary angle units; exact.
OdometryD noisy_odometry(const Odometry& odometry, const StepNoise& noise, const StepSpread& spread);
// The same with nothing rounded: deviates n (standard normal) times the sds.
OdometryD noisy_odometry(const OdometryD& odometry, double n_x, double n_y, double n_theta, const SpreadD& spread);

// Eq. 4.3.5 read backwards, "move, then turn": x + dx sin(theta) + dy cos(theta),
// y - dx cos(theta) + dy sin(theta), theta + dtheta (libm sin and cos).
PoseD move(const PoseD& pose, const OdometryD& noisy);
// The same on the grid localization.hpp documents for move_particle: theta
// at the nearest of 2,048 directions, sin and cos rounded to 1/4096 (libm's,
// rounded), the noisy odometry in whole 1/16 mm (noisy_odometry's), the
// rotated step rounded to 1/16 mm (ties up); not clamped. Exact in double.
PoseD move_on_grid(const PoseD& pose, const OdometryD& noisy);
// sin and cos in q12 (times 4096, whole) of the nearest of 2,048 directions
// to `deg` (ties up): libm's, rounded (the grid of move_particle, also the
// active head's rays).
struct GridSinCosD {
  double sin, cos;
};
GridSinCosD grid_sincos(double deg);

// ------------------------------------------------------------------ weigh (sec. 4.3)

// Eq. 4.3.12-4.3.13 at a distance (mm): sigma_lambda (mm), sigma_zeta (deg).
struct LineSigmaD {
  double lambda, zeta;
};
LineSigmaD line_sigma(double lambda);

// What the likelihoods leave out: nothing (the thesis's equations), or, as
// the core documents, a candidate whose exponent is 16 or more (the filter
// below uses that rule, so that "no particle could have made the reading"
// means what it means in the core).
enum class Cutoff { none, exponent16 };

// One candidate j (kFieldLines index) of eq. 4.3.7-4.3.10: lambda_j (mm),
// zeta_j (deg) from the pose; for lambda_j = 0, zeta_j on the side where
// rho_j - u > 0 (the thesis's "r > 0").
struct CandidateD {
  double lambda_j, zeta_j;
};
CandidateD line_candidate(const PoseD& pose, int j);

// Where eq. 4.3.13's sigma_zeta is evaluated: at the read lambda, as the
// core does (localization.hpp, line_noise), or at each candidate's lambda_j,
// as the thesis prints it (what the core's choice costs is measured against
// it: docs/localization.md, "The angle noise at the read distance").
// sigma_lambda is at lambda_j either way; both clamped to 4096 mm, as the core's.
enum class ZetaNoiseAt { reading, candidate };

// P(reading | pose), eq. 4.3.14 averaged over the reading's candidates
// (4.3.16-4.3.18), zeta - zeta_j wrapped (spec NOTE); 1 / (mm deg).
// sigma_zeta times params.line_zeta_sd_scale.
double line_likelihood(const PoseD& pose, const LineReadingD& reading, const FilterParams& params,
                       Cutoff cutoff = Cutoff::none, ZetaNoiseAt zeta_at = ZetaNoiseAt::reading);
// The reading's best possible likelihood: the density at the peak of one
// candidate at the read lambda, over the candidates' count (WeighResult::best).
double line_best(const LineReadingD& reading, const FilterParams& params);

// The landmark model (localization.hpp): with u the read direction theta +
// b and v = kLandmarks[k] - pose, the read distance d against v.u with sigma_d
// = max(landmark_distance_sd * d, landmark_distance_sd_min) and u x v against
// 0 with d sigma_b (sigma_b = landmark_bearing_sd in radians), Gaussian in
// each; 1 / (2 pi sigma_d sigma_b) exp(...) in 1 / (mm deg), sigma_b in deg.
double landmark_likelihood(const PoseD& pose, const LandmarkReadingD& reading, const FilterParams& params,
                           Cutoff cutoff = Cutoff::none);
double landmark_best(const LandmarkReadingD& reading, const FilterParams& params);

// Eq. 4.2.1 then 4.2.2: w_i L_i, scaled to sum to `total`; mean = sum w_i L_i
// / sum w_i (the weighted mean likelihood), nonzero = #(w_i L_i > 0). When
// every product is 0 the weights are returned as they were (the core's rule).
struct WeighD {
  std::vector<double> weights;
  double mean;
  int nonzero;
};
WeighD weigh(const std::vector<double>& weights, const std::vector<double>& likelihoods, double total);

// ------------------------------------------------------------------ re-place

// Systematic resampling, the core's rule on integer weights exactly (in
// 64-bit integers: N C_i < 2^41): with s the shift that brings a sum
// of 2^32 or more below 2^32 (0 otherwise), w_i' = w_i >> s, W = sum w_i',
// C_i = w_0' + ... + w_i', r = floor(u W / 2^32) for the generator's output
// u, the k-th new sample is the first i with N C_i > r + k W (N =
// kParticleCount). Returns the N indices; empty when W = 0.
std::vector<int> resample_indices(const std::vector<std::uint32_t>& weights, std::uint32_t u);
// The same for real weights and offset: the first i with C_i > (r + k W) / N,
// r = u W / 2^32.
std::vector<int> resample_indices(const std::vector<double>& weights, std::uint32_t u);

// ------------------------------------------------------------------ estimate

// Weighted means of x and y, the circular mean heading atan2(sum w sin,
// sum w cos), the weighted sds of x, y and of the headings' differences from
// the mean (wrapped). ok = false when the weights sum to 0 or the headings cancel.
struct EstimateD {
  bool ok;
  PoseD mean;
  double sd_x, sd_y, sd_theta;  // mm, mm, deg
};
EstimateD estimate(const std::vector<PoseD>& poses, const std::vector<double>& weights);

// ------------------------------------------------------------------ drawing from a reading

// localization.hpp's draw_from_line / draw_from_landmark in double, with the
// core's generator's outputs in the core's order (each attempt: the line
// (rng_below's rule, floor(u count / 2^32)), the point's fraction u / 2^32,
// for a painted line the side (the top bit), one output for the deviates of
// lambda and zeta (step_noise's n_x and n_y / 4096) with eq.
// 4.3.12-4.3.13's sds at the read lambda, or at
// 4096 mm beyond it as the core's table (line_noise: "clamped beyond"); for a
// landmark the direction from it, uniform over the arc that can reach the
// field (u / 2^32 of it), then one output for the deviates of the distance
// and the bearing (step_noise's n_x and n_y / 4096), the distance clamped to
// 8 m and the point on predict's grid (the nearest of 2,048 directions, sin
// and cos rounded to 1/4096), rounded to 1/16 mm). false when `attempts`
// draws all fell outside the field.
bool draw_from_line(const LineReadingD& reading, int attempts, Rng* rng, PoseD* out);
bool draw_from_landmark(const LandmarkReadingD& reading, const FilterParams& params, int attempts, Rng* rng,
                        PoseD* out);
// inside_field in double: |x| <= 1400, |y| <= 900, |x| + |y| <= 2000.
bool inside_field(double x, double y);

// ------------------------------------------------------------------ the whole filter in double

// The filter of localization.hpp with nothing quantized: the same generator
// (rng_seed, then rng_next, gauss_q12 and step_noise in the core's order), the same
// decisions (Cutoff::exponent16, so that nonzero and the thesis's reset read
// as in the core; the reset counts N - floor(N mean / threshold)), every
// value in double. Its random draws stay in step with the core's as long as
// the two take the same discrete decisions (which candidate a draw falls
// outside the field, how many samples a reset re-places).
struct Filter {
  std::vector<PoseD> poses;
  std::vector<double> weights;  // sum 1 after each normalize
  Rng rng;
  FilterParams params;
  int resets;
  ZetaNoiseAt zeta_at = ZetaNoiseAt::reading;  // the wall/line likelihood's sigma_zeta
};
void init_uniform(std::uint32_t seed, const FilterParams& params, Filter* filter);
void init_gaussian(std::uint32_t seed, const FilterParams& params, const PoseD& mean, double sd_mm, double sd_deg,
                   Filter* filter);
void predict(const Odometry& odometry, Filter* filter);

struct StepResultD {
  EstimateD estimate;
  int replaced, rejected;
};
// predict, then each reading (lines first, then landmarks): weigh, normalize
// and re-place unless every product is 0, then the reset; then the estimate.
StepResultD srl_step(const Odometry& odometry, const std::vector<LineReadingD>& lines,
                     const std::vector<LandmarkReadingD>& landmarks, Filter* filter);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_LOCALIZATION_HPP
