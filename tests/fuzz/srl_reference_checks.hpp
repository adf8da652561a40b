// The SRL fuzz target's comparisons with the double reference
// (src/reference/localization): the landmark likelihood, the reset's draws
// and the estimate, each to the differential tests' bounds
// (tests/test_localization_differential.cpp) or to a bound derived here
// where the fuzzer's raw filters go beyond what those tests cover.
#ifndef TURF_TESTS_FUZZ_SRL_REFERENCE_CHECKS_HPP
#define TURF_TESTS_FUZZ_SRL_REFERENCE_CHECKS_HPP

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_input.hpp"
#include "reference/localization.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace fuzz {

// The landmark likelihood against the reference over the pose's 1/16 mm
// neighbourhood (the core's grid), within the differential test's 2e-3 of the
// reading's best plus 2 units.
inline void check_landmark_likelihood(const Pose& pose, const LandmarkReading& r, const FilterParams& params) {
  likelihood_q31 l = 0xDEADBEEFu;
  const Status s = landmark_likelihood(pose, r, params, &l);
  const bool valid = check_filter_params(params) == Status::ok && r.landmark >= 0 && r.landmark < kLandmarkCount &&
                     r.distance > 0;
  FUZZ_CHECK(s == (valid ? Status::ok : Status::invalid_argument));
  if (s != Status::ok) {
    FUZZ_CHECK(l == 0xDEADBEEFu);
    return;
  }
  const ref::LandmarkReadingD rd = ref::from_core(r);
  // A position beyond kPoseLimit is read at the limit (localization.hpp).
  const ref::PoseD pd = ref::from_core(Pose{clamp_to_pose_limit(pose.x), clamp_to_pose_limit(pose.y), pose.theta});
  double lo = 1e300, hi = -1e300;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const ref::PoseD q{pd.x + dx / 16.0, pd.y + dy / 16.0, pd.theta};
      const double v = ref::landmark_likelihood(q, rd, params) * ref::kLikelihoodScale;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  const double slack = 2e-3 * ref::landmark_best(rd, params) * ref::kLikelihoodScale + 2;
  FUZZ_CHECK(l >= lo - slack && l <= hi + slack);
}

// How far (mm) a point is from the field's edge (inside_field: |x| <= 1400,
// |y| <= 900, |x| + |y| <= 2000), inside or out.
inline double field_edge_distance(double x, double y) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double d = std::fmin(std::fmin(std::fabs(1400 - ax), std::fabs(900 - ay)), std::fabs(2000 - ax - ay) / std::sqrt(2.0));
  return d;
}

// A reset (reset_from_line or reset_from_landmark) replayed: `mid` is the
// filter after the weigh, `after` after the reset, `rule` the one the reset
// read. The samples to re-place by the documented rule (localization.hpp),
// the slots (s + floor(k N / n)) mod N from s = rng_below(N), each slot the
// public draw's result with the mean weight, or unchanged where every attempt
// fell outside: bit for bit. Each draw against the reference's: within the
// differential test's 0.3 mm and 0.001 deg, until the first draw where the
// two decide differently whether a point is inside the field, which must be a
// point within 0.5 mm (plus the slack below) of its edge (the reference's
// generator is then out of step, so the rest is not compared). `extra_slack`
// gives, for the reference's point, what more than 0.3 mm a draw may be off
// (fuzz finding 17, docs/reliability.md): a line's, 0.1 mm (the core's sigma_lambda is
// rounded to 1/16 mm at the table's steps and interpolated with a floor, up
// to 3/32 mm off, times a deviate of up to 3.3, plus three roundings to
// 1/16 mm: 0.40 mm in all); a landmark's, one step of predict's grid of
// 2,048 directions at the point's distance from the landmark (where the arc's
// direction is within rounding of a half step, the two take neighbouring
// directions).
template <typename Reading, typename CoreDraw, typename RefDraw, typename ExtraSlack>
void check_reset(const Reading& reading, const WeighResult& w, ResetRule rule, const ParticleFilter& mid,
                 const ParticleFilter& after, std::int32_t replaced, Status status, CoreDraw core_draw,
                 RefDraw ref_draw, ExtraSlack extra_slack) {
  std::int32_t n = 0;
  if (rule != ResetRule::never && w.nonzero == 0) {
    n = kParticleCount;
  } else if (rule == ResetRule::lenser) {
    const std::uint64_t threshold = (std::uint64_t{w.best} * mid.params.reset_threshold) >> 16;
    if (w.mean < threshold) n = kParticleCount - static_cast<std::int32_t>(std::uint64_t{w.mean} * kParticleCount / threshold);
  }
  std::uint64_t total = 0;
  for (const Particle& p : mid.particles) total += p.weight;
  const auto mean_weight = static_cast<std::uint32_t>(total == 0 ? kWeightTotal / kParticleCount : total / kParticleCount);
  ParticleFilter want = mid;
  Rng ref_rng{};
  bool ref_in_step = true;
  std::int32_t drawn = 0;
  const std::uint32_t start = n > 0 ? rng_below(&want.rng, kParticleCount) : 0;
  ref_rng = want.rng;
  for (std::int32_t k = 0; k < n; ++k) {
    const std::uint32_t slot = (start + static_cast<std::uint32_t>(k * kParticleCount / n)) % kParticleCount;
    Pose p{};
    const bool core_ok = core_draw(reading, mid.params, &want.rng, &p) == Status::ok;
    if (core_ok) {
      want.particles[slot] = Particle{p, mean_weight};
      ++drawn;
    }
    if (!ref_in_step) continue;
    ref::PoseD q{0, 0, 0};
    const bool ref_ok = ref_draw(reading, mid.params, &ref_rng, &q);
    const bool same = core_ok == ref_ok && std::memcmp(&ref_rng, &want.rng, sizeof ref_rng) == 0;
    if (same && core_ok) {
      const double slack = 0.3 + extra_slack(reading, q);
      FUZZ_CHECK(std::fabs(p.x / 16.0 - q.x) <= slack && std::fabs(p.y / 16.0 - q.y) <= slack &&
                 std::fabs(ref::wrap_deg(ref::deg_of(p.theta) - q.theta)) <= 0.001);
    } else if (!same) {
      const ref::PoseD pd = ref::from_core(p);
      FUZZ_CHECK((core_ok && field_edge_distance(pd.x, pd.y) <= 0.5 + extra_slack(reading, pd)) ||
                 (ref_ok && field_edge_distance(q.x, q.y) <= 0.5 + extra_slack(reading, q)));
      ref_in_step = false;
    }
  }
  want.resets += drawn;
  FUZZ_CHECK(replaced == drawn);
  FUZZ_CHECK(status == (n > 0 && drawn == 0 ? Status::out_of_range : Status::ok));
  FUZZ_CHECK(std::memcmp(&want, &after, sizeof want) == 0);
}

// The estimate against the reference, given the weights as the core reads
// them (localization.hpp: shifted so that they sum below 2^31; the spreads
// over those weights' top 23 bits, differences within 8 m): the means within
// 0.1 mm; the heading within 0.1 deg (the differential test's bound) plus
// what the grid's headings (2,048 directions, cos and sin in q12: each
// unit vector within 0.0016) can turn a resultant of length R (a share of
// the weight): 0.0016 / R rad; each spread within 1 mm (0.1 deg) plus how far
// the reference's centre for the spreads' weights lies from the core's mean.
inline void check_estimate(const ParticleFilter& f, const PoseEstimate& e) {
  std::uint64_t sum = 0;
  for (const Particle& p : f.particles) sum += p.weight;
  int shift = 0;
  if (sum >= kWeightTotal) {
    while ((sum >> shift) >= (std::uint64_t{1} << 31)) ++shift;
  }
  std::vector<ref::PoseD> poses;
  std::vector<double> weights, top_weights;
  double c = 0, s = 0, total = 0;
  for (const Particle& p : f.particles) {
    const ref::PoseD q = ref::from_core(Pose{clamp_to_pose_limit(p.pose.x), clamp_to_pose_limit(p.pose.y), p.pose.theta});
    const double w = static_cast<double>(p.weight >> shift);
    poses.push_back(q);
    weights.push_back(w);
    top_weights.push_back(static_cast<double>((p.weight >> shift) >> 8));
    c += w * std::cos(q.theta * M_PI / 180);
    s += w * std::sin(q.theta * M_PI / 180);
    total += w;
  }
  const ref::EstimateD d = ref::estimate(poses, weights);
  if (!d.ok) return;
  FUZZ_CHECK(std::fabs(e.mean.x / 16.0 - d.mean.x) <= 0.1 && std::fabs(e.mean.y / 16.0 - d.mean.y) <= 0.1);
  const double r = std::hypot(c, s) / total;
  const double dtheta = std::fabs(ref::wrap_deg(ref::deg_of(e.mean.theta) - d.mean.theta));
  FUZZ_CHECK(r <= 0.0 || dtheta <= 0.1 + 0.0016 / r * 180 / M_PI);
  const ref::EstimateD t = ref::estimate(poses, top_weights);
  if (!t.ok) return;
  bool within_8m = true, clear_of_antipode = true;
  const double off_theta = std::fabs(ref::wrap_deg(ref::deg_of(e.mean.theta) - t.mean.theta));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (top_weights[i] == 0) continue;
    within_8m = within_8m && std::fabs(poses[i].x - e.mean.x / 16.0) < 8190 && std::fabs(poses[i].y - e.mean.y / 16.0) < 8190;
    const double from_mean = std::fabs(ref::wrap_deg(poses[i].theta - t.mean.theta));
    clear_of_antipode = clear_of_antipode && from_mean < 180 - off_theta - 0.01;
  }
  if (within_8m) {
    FUZZ_CHECK(std::fabs(e.sd_x / 16.0 - t.sd_x) <= 1.0 + std::fabs(e.mean.x / 16.0 - t.mean.x));
    FUZZ_CHECK(std::fabs(e.sd_y / 16.0 - t.sd_y) <= 1.0 + std::fabs(e.mean.y / 16.0 - t.mean.y));
  }
  if (clear_of_antipode) FUZZ_CHECK(std::fabs(e.sd_theta_deg_q16 / 65536.0 - t.sd_theta) <= 0.1 + off_theta);
}

}  // namespace fuzz
}  // namespace turf

#endif  // TURF_TESTS_FUZZ_SRL_REFERENCE_CHECKS_HPP
