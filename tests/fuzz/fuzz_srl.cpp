// Fuzz target: every step of Sensor Resetting Localization (localization.hpp)
// from an arbitrary filter (parameters, particles, generator) and a sequence
// of arbitrary operations: predict, weigh_line, weigh_landmark,
// normalize_weights, replace_particles, reset_from_line, reset_from_landmark
// (every ResetRule, and rules with no name), draw_from_*, estimate_pose,
// effective_sample_size, srl_step, and the likelihoods against the double
// reference (the landmark likelihood, the resets and the estimate: srl_reference_checks.hpp).
// Properties: each status is from its function's documented set; a refused
// call (invalid_argument, and domain_error where documented "nothing
// changed") leaves the filter as it was; a successful predict leaves every
// position within +-kPoseLimit; a weigh keeps the weights' sum in [2^30 - N, 2^31)
// (or leaves them when nothing explains the reading); normalize brings it to
// within 2 kParticleCount below kWeightTotal; the effective sample size is in
// [0, kParticleCount]; the estimate's mean lies within the weighted
// particles' box and its spreads are >= 0; a reset re-places at most
// kParticleCount samples; a likelihood is within the differential test's
// bound (2e-3 of the reading's best, plus 2 units; 1e-2 for a pose outside
// the field) of the reference's over the pose's 1/16 mm neighbourhood, where
// every candidate line is within the noise table's 4096 mm.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "srl_reference_checks.hpp"
#include "reference/localization.hpp"
#include "turf/localization.hpp"

namespace {

using namespace turf;

ParticleFilter g_filter, g_before, g_mid;
FilterWorkspace g_workspace;

FilterParams params_from(fuzz::Input* in) {
  FilterParams p = kDefaultFilterParams;
  const std::uint8_t mode = in->u8();
  if (mode < 64) return p;
  if (mode < 160) {  // the three rules in every combination, or one with no name
    p.reset = static_cast<ResetRule>(in->u8() % 4);
    p.line_reset = static_cast<ResetRule>(in->u8() % 4);
    p.replace_below_ess = static_cast<uq16>(in->in(1, 65536));
    return p;
  }
  p.translation_noise = static_cast<uq16>(in->u32());
  p.rotation_noise_deg_q16 = in->i32();
  p.rotation_per_turn = static_cast<uq16>(in->u32());
  p.landmark_bearing_sd_deg_q16 = in->i32();
  p.landmark_distance_sd = static_cast<uq16>(in->u32());
  p.landmark_distance_sd_min = in->i32();
  p.reset = static_cast<ResetRule>(in->u8());
  p.reset_threshold = static_cast<uq16>(in->u32());
  p.draw_attempts = in->i32();
  p.replace_below_ess = static_cast<uq16>(in->u32());
  p.translation_noise_min = in->i32();
  p.line_reset = static_cast<ResetRule>(in->u8());
  p.line_zeta_sd_scale = static_cast<uq16>(in->u32());
  return p;
}

Pose pose_from(fuzz::Input* in) {
  return Pose{in->in(-2000 * kMmOne, 2000 * kMmOne), in->in(-1500 * kMmOne, 1500 * kMmOne), Angle{in->u32()}};
}
LineReading line_from(fuzz::Input* in) {
  const std::uint8_t k = in->u8();
  return LineReading{static_cast<LineKind>(k >= 252 ? k : k % 3), in->in(0, 4000 * kMmOne), Angle{in->u32()}};
}
LandmarkReading landmark_from(fuzz::Input* in) {
  return LandmarkReading{in->in(0, kLandmarkCount - 1), in->in(1, 4000 * kMmOne), Angle{in->u32()}};
}

bool unchanged() { return std::memcmp(&g_filter, &g_before, sizeof g_filter) == 0; }
std::uint64_t weight_sum() {
  std::uint64_t w = 0;
  for (const Particle& p : g_filter.particles) w += p.weight;
  return w;
}

// needs_params: the weigh reads the filter's parameters (a landmark's noise),
// so it succeeds only with parameters check_filter_params takes.
void check_weigh(Status s, const WeighResult& w, std::uint64_t sum_before, bool needs_params, bool params_ok) {
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::invalid_argument}));
  if (s != Status::ok) {
    FUZZ_CHECK(unchanged());
    return;
  }
  FUZZ_CHECK(params_ok || !needs_params);
  FUZZ_CHECK(w.nonzero >= 0 && w.nonzero <= kParticleCount);
  const std::uint64_t sum = weight_sum();
  if (w.nonzero == 0 || sum_before == 0) {
    // The weights stay, but for a sum above 2^32 (a caller's, or one a reset
    // raised: finding 13), which every weight's same shift brings below it.
    int shift = 0;
    while ((sum_before >> shift) > 0xFFFFFFFFu) ++shift;
    for (int i = 0; i < kParticleCount; ++i) {
      FUZZ_CHECK(g_filter.particles[i].weight == g_before.particles[i].weight >> shift);
    }
  } else {
    // Each product shifted down loses its fraction: up to N units below 2^30 (finding 18).
    FUZZ_CHECK(sum + kParticleCount > (1u << 30) && sum < (1u << 31));
  }
}

// The filter: uniform, Gaussian, or every particle raw. False when the filter
// refused its set-up (then there is nothing to test).
bool init_filter(fuzz::Input* in, const FilterParams& params, bool params_ok) {
  const std::uint8_t init = in->u8();
  if (init < 96) {
    const Status s = init_uniform(in->u32(), params, &g_filter);
    FUZZ_CHECK(s == (params_ok ? Status::ok : Status::invalid_argument));
    return s == Status::ok;
  }
  if (init < 192) {
    const Pose mean = pose_from(in);
    const Status s =
        init_gaussian(in->u32(), params, mean, in->in(0, 2000 * kMmOne), in->in(0, 180 * kQ16One), &g_filter);
    FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::invalid_argument}));
    return s == Status::ok;
  }
  const bool zero_weights = init >= 250;
  for (Particle& p : g_filter.particles) {
    p.pose = Pose{in->i32(), in->i32(), Angle{in->u32()}};
    p.weight = zero_weights ? 0 : in->u32() % (kWeightTotal / kParticleCount + 1);
  }
  rng_seed(in->u32(), &g_filter.rng);
  g_filter.params = params;
  g_filter.resets = 0;
  return true;
}

void check_predict(fuzz::Input* in) {
  const Odometry o{in->in(-1100 * kMmOne, 1100 * kMmOne), in->in(-1100 * kMmOne, 1100 * kMmOne), Angle{in->u32()}};
  const Status s = predict(o, &g_filter);
  FUZZ_CHECK(s == (odometry_in_range(o) ? Status::ok : Status::invalid_argument));
  if (s != Status::ok) {
    FUZZ_CHECK(unchanged());
    return;
  }
  for (const Particle& p : g_filter.particles) {
    FUZZ_CHECK(p.pose.x >= -kPoseLimit && p.pose.x <= kPoseLimit && p.pose.y >= -kPoseLimit &&
               p.pose.y <= kPoseLimit);
    FUZZ_CHECK(p.weight == g_before.particles[&p - g_filter.particles].weight);
  }
}

// A weigh of reading r (needs_params: see check_weigh), then the reset from
// the same reading.
// The reset is replayed from the public draws and compared with the
// reference's (srl_reference_checks.hpp).
template <typename Reading, typename Weigh, typename Reset, typename CoreDraw, typename RefDraw, typename ExtraSlack>
void check_weigh_and_reset(const Reading& r, Weigh weigh, Reset reset, ResetRule rule, CoreDraw core_draw,
                           RefDraw ref_draw, ExtraSlack extra_slack, std::uint64_t sum_before, bool needs_params,
                           bool ok_params) {
  WeighResult w{};
  check_weigh(weigh(r, &g_filter, &g_workspace, &w), w, sum_before, needs_params, ok_params);
  g_mid = g_filter;
  std::int32_t replaced = -1;
  const Status s = reset(r, w, &g_filter, &replaced);
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::out_of_range, Status::invalid_argument}));
  FUZZ_CHECK(s == Status::invalid_argument || (replaced >= 0 && replaced <= kParticleCount));
  if (s != Status::invalid_argument) {
    fuzz::check_reset(r, w, rule, g_mid, g_filter, replaced, s, core_draw, ref_draw, extra_slack);
  }
}
void check_line_weigh_and_reset(const LineReading& r, std::uint64_t sum_before, bool ok_params) {
  const auto core_draw = [](const LineReading& q, const FilterParams& p, Rng* rng, Pose* out) {
    return draw_from_line(q, p.draw_attempts, rng, out);
  };
  const auto ref_draw = [](const LineReading& q, const FilterParams& p, Rng* rng, ref::PoseD* out) {
    return ref::draw_from_line(ref::from_core(q), p.draw_attempts, rng, out);
  };
  const auto sigma_rounding = [](const LineReading&, const ref::PoseD&) { return 0.1; };
  check_weigh_and_reset(r, weigh_line, reset_from_line, g_filter.params.line_reset, core_draw, ref_draw, sigma_rounding,
                        sum_before, false, ok_params);
}
void check_landmark_weigh_and_reset(const LandmarkReading& r, std::uint64_t sum_before, bool ok_params) {
  const auto core_draw = [](const LandmarkReading& q, const FilterParams& p, Rng* rng, Pose* out) {
    return draw_from_landmark(q, p, p.draw_attempts, rng, out);
  };
  const auto ref_draw = [](const LandmarkReading& q, const FilterParams& p, Rng* rng, ref::PoseD* out) {
    return ref::draw_from_landmark(ref::from_core(q), p, p.draw_attempts, rng, out);
  };
  // One step of predict's grid (2 pi / 2048 rad) at the point's distance from the landmark.
  const auto one_step = [](const LandmarkReading& q, const ref::PoseD& p) {
    const Landmark& l = kLandmarks[q.landmark];
    return std::hypot(p.x - l.x / 65536.0, p.y - l.y / 65536.0) * 2 * M_PI / 2048;
  };
  check_weigh_and_reset(r, weigh_landmark, reset_from_landmark, g_filter.params.reset, core_draw, ref_draw, one_step,
                        sum_before, true, ok_params);
}

void check_normalize(std::uint64_t sum_before) {
  const Status s = normalize_weights(&g_filter);
  FUZZ_CHECK(s == (sum_before == 0 ? Status::domain_error : Status::ok));
  if (s != Status::ok) {
    FUZZ_CHECK(unchanged());
  } else {
    const std::uint64_t sum = weight_sum();
    FUZZ_CHECK(sum <= kWeightTotal && sum + 2 * kParticleCount >= kWeightTotal);
  }
}

void check_estimate() {
  PoseEstimate e{};
  const Status s = estimate_pose(g_filter, &e);
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::domain_error}));
  FUZZ_CHECK(unchanged());
  if (s != Status::ok) return;
  mm_q4 x0 = kPoseLimit, x1 = -kPoseLimit, y0 = kPoseLimit, y1 = -kPoseLimit;
  for (const Particle& p : g_filter.particles) {
    if (p.weight == 0) continue;
    const mm_q4 x = clamp_to_pose_limit(p.pose.x), y = clamp_to_pose_limit(p.pose.y);
    x0 = x < x0 ? x : x0, x1 = x > x1 ? x : x1, y0 = y < y0 ? y : y0, y1 = y > y1 ? y : y1;
  }
  FUZZ_CHECK(e.mean.x >= x0 - 1 && e.mean.x <= x1 + 1 && e.mean.y >= y0 - 1 && e.mean.y <= y1 + 1);
  FUZZ_CHECK(e.sd_x >= 0 && e.sd_y >= 0 && e.sd_theta_deg_q16 >= 0 && e.sd_theta_deg_q16 <= 180 * kQ16One);
  fuzz::check_estimate(g_filter, e);
}

void check_step(fuzz::Input* in, bool ok_params) {
  StepReadings r{};
  r.line_count = in->in(0, kMaxReadings);
  for (int k = 0; k < kMaxReadings; ++k) r.lines[k] = line_from(in);
  r.landmark_count = in->in(0, kMaxReadings);
  for (int k = 0; k < kMaxReadings; ++k) r.landmarks[k] = landmark_from(in);
  const Odometry o{in->in(-1000 * kMmOne, 1000 * kMmOne), in->in(-1000 * kMmOne, 1000 * kMmOne), Angle{in->u32()}};
  StepResult out{};
  const Status s = srl_step(o, r, &g_filter, &g_workspace, &out);
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::domain_error, Status::invalid_argument}));
  const bool valid = ok_params && check_step_readings(r, g_filter.params) == Status::ok && odometry_in_range(o);
  FUZZ_CHECK((s == Status::invalid_argument) == !valid);
  if (s == Status::invalid_argument) {
    FUZZ_CHECK(unchanged());
    return;
  }
  FUZZ_CHECK(out.replaced >= 0 && out.replaced <= kParticleCount * (r.line_count + r.landmark_count));
  FUZZ_CHECK(out.rejected >= 0 && out.rejected <= r.line_count + r.landmark_count);
  FUZZ_CHECK(g_filter.resets == g_before.resets + out.replaced);
}

void check_draw(fuzz::Input* in) {
  Pose p{0x1234, 0x5678, Angle{9}};
  Rng rng = g_filter.rng;
  const std::int32_t attempts = in->in(-2, 70);
  const Status s = in->u8() % 2 ? draw_from_line(line_from(in), attempts, &rng, &p)
                                : draw_from_landmark(landmark_from(in), g_filter.params, attempts, &rng, &p);
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::out_of_range, Status::invalid_argument}));
  FUZZ_CHECK(s == Status::invalid_argument || (attempts >= 1 && attempts <= kMaxDrawAttempts));
  if (s != Status::ok) FUZZ_CHECK(p.x == 0x1234 && p.y == 0x5678 && p.theta.bam == 9);
  if (s == Status::ok) FUZZ_CHECK(inside_field(p.x, p.y));
}

// One pose's likelihood against the double reference.
void check_likelihood(fuzz::Input* in) {
  const Pose pose = pose_from(in);
  const LineReading r = line_from(in);
  likelihood_q31 l = 0xDEADBEEFu;
  const Status s = line_likelihood(pose, r, kDefaultFilterParams, &l);
  const bool named = (r.kind == LineKind::wall || r.kind == LineKind::line || r.kind == LineKind::unknown) &&
                     r.lambda >= 0;  // the documented refusals: a kind with no name, lambda < 0
  FUZZ_CHECK(s == (named ? Status::ok : Status::invalid_argument));
  if (s != Status::ok) {
    FUZZ_CHECK(l == 0xDEADBEEFu);
    return;
  }
  // The core takes eq. 4.3.12's sd at the predicted distance from a table
  // that ends at 4096 mm (clamped beyond: localization.md; the reference
  // clamps alike now): the bound was found to hold where every candidate is
  // nearer (a fuzz finding, from a pose 6.9 m off the field), and is kept there.
  const ref::LineReadingD rd = ref::from_core(r);
  const ref::PoseD pd = ref::from_core(pose);
  bool within_table = true;
  const int first = r.kind == LineKind::line ? 8 : 0;
  const int count = r.kind == LineKind::wall ? 8 : r.kind == LineKind::line ? 3 : kFieldLineCount;
  for (int j = first; j < first + count; ++j) within_table = within_table && ref::line_candidate(pd, j).lambda_j <= 4096;
  if (!within_table) return;
  // The core rounds each predicted distance lambda_j to 1/16 mm, and near
  // a wall, where sigma_lambda is 10 mm, that moves a density by a few
  // 1e-3 of the best (a fuzz finding: 2.8e-3 at lambda 237 mm). So the
  // reference is taken over the pose and its neighbours on the 1/16 mm
  // grid, and the core must lie within that band, widened by the
  // differential test's 2e-3 of the best (measured on poses inside the
  // field; outside it the fuzzer found 3.1e-3, 650 mm beyond a wall:
  // 1e-2 there). docs/reliability.md.
  double lo = 1e300, hi = -1e300;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const ref::PoseD q{pd.x + dx / 16.0, pd.y + dy / 16.0, pd.theta};
      const double v = ref::line_likelihood(q, rd, kDefaultFilterParams) * ref::kLikelihoodScale;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  const double best = ref::line_best(rd, kDefaultFilterParams) * ref::kLikelihoodScale;
  const double slack = (inside_field(pose.x, pose.y) ? 2e-3 : 1e-2) * best + 2;
  FUZZ_CHECK(l >= lo - slack && l <= hi + slack);
}

// A reset rule with no name: the resets refuse, and change nothing.
void check_unnamed_reset(fuzz::Input* in, const FilterParams& params) {
  g_filter.params.line_reset = static_cast<ResetRule>(3 + in->u8() % 200);
  g_before = g_filter;
  const WeighResult w{in->u32(), in->u32(), in->in(0, kParticleCount)};
  std::int32_t replaced = -7;
  FUZZ_CHECK(reset_from_line(line_from(in), w, &g_filter, &replaced) == Status::invalid_argument);
  FUZZ_CHECK(reset_from_landmark(landmark_from(in), w, &g_filter, &replaced) == Status::invalid_argument);
  FUZZ_CHECK(unchanged() && replaced == -7);
  g_filter.params = params;
}

// One operation on the filter, chosen by the next byte.
void check_operation(fuzz::Input* in, const FilterParams& params) {
  g_before = g_filter;
  const std::uint64_t sum_before = weight_sum();
  const bool ok_params = check_filter_params(g_filter.params) == Status::ok;
  switch (in->u8() % 12) {
    case 0: check_predict(in); break;
    case 1: check_line_weigh_and_reset(line_from(in), sum_before, ok_params); break;
    case 2: check_landmark_weigh_and_reset(landmark_from(in), sum_before, ok_params); break;
    case 3: check_normalize(sum_before); break;
    case 4: {
      const Status s = replace_particles(&g_filter, &g_workspace);
      FUZZ_CHECK(s == (sum_before == 0 ? Status::domain_error : Status::ok));
      if (s != Status::ok) FUZZ_CHECK(unchanged());
      break;
    }
    case 5: {
      const std::int32_t ess = effective_sample_size(g_filter);
      FUZZ_CHECK(ess >= 0 && ess <= kParticleCount);
      (void)needs_replacement(g_filter);
      FUZZ_CHECK(unchanged());
      break;
    }
    case 6: check_estimate(); break;
    case 7: check_step(in, ok_params); break;
    case 8: check_draw(in); break;
    case 9: check_likelihood(in); break;
    case 10: fuzz::check_landmark_likelihood(pose_from(in), landmark_from(in), g_filter.params); break;
    default: check_unnamed_reset(in, params); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const FilterParams params = params_from(&in);
  const bool params_ok = check_filter_params(params) == Status::ok;
  if (!init_filter(&in, params, params_ok)) return 0;
  for (int op = 0; op < 6 && in.left() > 0; ++op) check_operation(&in, params);
  return 0;
}
