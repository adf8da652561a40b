// The cycle harness's Sensor Resetting Localization modes (srl_list,
// srl_stages, srl_steps; usage: bench/cycle_harness.cpp) on the filter states
// of bench/srl_states.hpp.
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "core/localization/likelihood_kernel.hpp"
#include "core/localization/line_kernel.hpp"
#include "cycle_harness.hpp"
#include "head_views.hpp"
#include "srl_states.hpp"
#include "turf/head.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace bench {

namespace {

int srl_build_states(SrlState* states) {
  static FilterWorkspace workspace;
  for (int k = 0; k < kSrlStateCount; ++k) {
    if (!bench::srl_build_state(k, &states[k], &workspace)) {
      std::fprintf(stderr, "cycle_harness: srl state %d: a step failed\n", k);
      return 1;
    }
  }
  return 0;
}

// How the line kernel's tests sort a reading's (particle, candidate) pairs:
// in the particle's window (tested at all), within the lambda reach of
// lambda_j's interval, within both reaches, and with a density above 0 (exp evaluated):
// the kernel's own tests (line_kernel.hpp), counted.
struct SrlReachCounts {
  std::int32_t in_window, in_lambda, in_both, exps;
};
SrlReachCounts srl_reach_counts(const LineReading& r, const ParticleFilter& f) {
  SrlReachCounts n{0, 0, 0, 0};
  line_kernel::LineContext c{};
  if (!line_kernel::make_context(r, f.params.line_zeta_sd_scale, &c)) return n;
  static line_kernel::CandidateWindows windows;
  line_kernel::make_windows(c, &windows);
  for (const Particle& particle : f.particles) {
    const mm_q4 x = clamp_to_pose_limit(particle.pose.x), y = clamp_to_pose_limit(particle.pose.y);
    const Angle zeta_plus_theta = c.zeta + particle.pose.theta;
    const int row = line_kernel::window_row(windows, x, y, zeta_plus_theta);
    for (int w = 0; w < windows.count[row]; ++w) {
      const SrlLine& line = kSrlLines.line[windows.line[row][w]];
      const mm_q4 s = line.rho - line_kernel::project(line.direction, x, y);
      line_kernel::PairTerms t{};
      ++n.in_window;
      const bool in_both = line_kernel::within_reach(c, line, s, zeta_plus_theta, &t);
      n.in_lambda += t.dlambda < likelihood::noise_entry(t.lambda_j).reach_lambda_q4 ? 1 : 0;
      if (!in_both) continue;
      ++n.in_both;
      n.exps += line_kernel::pair_gaussian(c, t) != 0 ? 1 : 0;
    }
  }
  return n;
}

const char* srl_kind_name(LineKind kind) {
  return kind == LineKind::wall ? "wall" : kind == LineKind::line ? "line" : "unknown";
}

// One list line (srl_list): phase function scenario state pose kind lambda_mm
// zeta_deg tested in_lambda in_both exps nonzero replaced resampled ("-":
// not applicable; resampled: 1 when the step re-placed, as srl_step decides).
void srl_print(const char* phase, const char* function, const SrlState& s, int k, const char* kind, double lambda_mm,
               double zeta_deg, const SrlReachCounts* n, int nonzero, int replaced,
               int resampled = -1) {
  std::printf("%s %s %s %d %s %s", phase, function, kSrlScenarios[s.scenario], k, kSrlPoses[s.pose].name, kind);
  if (lambda_mm >= 0) {
    std::printf(" %.1f %.1f", lambda_mm, zeta_deg);
  } else {
    std::printf(" - -");
  }
  if (n != nullptr) {
    std::printf(" %d %d %d %d", n->in_window, n->in_lambda, n->in_both, n->exps);
  } else {
    std::printf(" - - - -");
  }
  for (const int v : {nonzero, replaced, resampled}) {
    if (v >= 0) {
      std::printf(" %d", v);
    } else {
      std::printf(" -");
    }
  }
  std::printf("\n");
}
double srl_mm(mm_q4 v) { return static_cast<double>(v) / kMmOne; }
double srl_deg(Angle a) { return static_cast<double>(angle_to_deg_q16(a)) / kQ16One; }

// The measured calls (usage: the top of bench/cycle_harness.cpp); `list`
// prints them instead of being traced (the same calls, in the same order).
void srl_measure(bool stages, bool list, const SrlState* states) {
  static ParticleFilter f, predicted;
  static FilterWorkspace workspace;
  for (int k = 0; k < kSrlStateCount; ++k) {
    const SrlState& s = states[k];
    const SrlPose& p = kSrlPoses[s.pose];
    const Pose truth = srl_walk(s.truth, s.filter.params);
    const LineReading lines[4] = {srl_line_reading(truth, p.wall, LineKind::wall),
                                  srl_line_reading(truth, p.line, LineKind::line),
                                  srl_line_reading(truth, p.wall, LineKind::unknown),
                                  srl_line_reading(truth, p.line, LineKind::unknown)};
    const LandmarkReading landmark = srl_landmark_reading(truth, p.landmark);
    WeighResult w{};
    if (stages) {
      f = s.filter;
      g_sink = static_cast<std::int32_t>(predict(kSrlOdometry, &f));
      if (list) srl_print("stages", "predict", s, k, "-", -1, 0, nullptr, -1, -1);
      predicted = f;
      g_sink = static_cast<std::int32_t>(weigh_landmark(landmark, &f, &workspace, &w)) + w.nonzero;
      if (list) {
        srl_print("stages", "weigh_landmark", s, k, "landmark", srl_mm(landmark.distance), srl_deg(landmark.bearing),
                  nullptr, w.nonzero, -1);
      }
      for (const LineReading& r : lines) {
        f = predicted;
        g_sink = static_cast<std::int32_t>(weigh_line(r, &f, &workspace, &w)) + w.nonzero;
        if (list) {
          const SrlReachCounts n = srl_reach_counts(r, predicted);
          srl_print("stages", "weigh_line", s, k, srl_kind_name(r.kind), srl_mm(r.lambda), srl_deg(r.zeta),
                    &n, w.nonzero, -1);
        }
      }
      // The state the last weigh (unknown kind, the painted line) left.
      g_sink = static_cast<std::int32_t>(normalize_weights(&f));
      if (list) srl_print("stages", "normalize_weights", s, k, "-", -1, 0, nullptr, -1, -1);
      g_sink = effective_sample_size(f);
      if (list) srl_print("stages", "effective_sample_size", s, k, "-", -1, 0, nullptr, -1, -1);
      g_sink = static_cast<std::int32_t>(replace_particles(&f, &workspace));
      if (list) srl_print("stages", "replace_particles", s, k, "-", -1, 0, nullptr, -1, -1);
      std::int32_t replaced = 0;
      g_sink = static_cast<std::int32_t>(reset_from_line(lines[3], w, &f, &replaced)) + replaced;
      if (list) srl_print("stages", "reset_from_line", s, k, "unknown", srl_mm(lines[3].lambda), srl_deg(lines[3].zeta),
                          nullptr, w.nonzero, replaced);
      PoseEstimate e{};
      g_sink = static_cast<std::int32_t>(estimate_pose(f, &e)) + e.mean.x;
      if (list) srl_print("stages", "estimate_pose", s, k, "-", -1, 0, nullptr, -1, -1);
    } else {
      for (int i = 2; i < 4; ++i) {
        StepReadings readings{};
        readings.line_count = 1;
        readings.lines[0] = lines[i];
        StepResult result{};
        f = s.filter;
        g_sink = static_cast<std::int32_t>(srl_step(kSrlOdometry, readings, &f, &workspace, &result)) +
                 result.replaced;
        if (list) {
          // What the step's weigh saw: the same predict on a copy (the same bits).
          predicted = s.filter;
          (void)predict(kSrlOdometry, &predicted);
          const SrlReachCounts n = srl_reach_counts(lines[i], predicted);
          (void)weigh_line(lines[i], &predicted, &workspace, &w);
          // srl_step's rule: normalize and test the ESS only after a weigh
          // some particle survived.
          int resampled = 0;
          if (w.nonzero > 0) {
            (void)normalize_weights(&predicted);
            resampled = needs_replacement(predicted) ? 1 : 0;
          }
          srl_print("steps", "srl_step", s, k, "unknown", srl_mm(lines[i].lambda), srl_deg(lines[i].zeta), &n,
                    w.nonzero, result.replaced, resampled);
        }
      }
    }
  }
}

// srl_head: choose_head on every state with the closed loop's three sets of
// views (head_views.hpp: the 5 wall/line views, the 5 landmark views, all
// 10), in that order: call 3 k + set for state k.
int srl_head(const SrlState* states) {
  HeadView views[kLoopHeadViews];
  if (!loop_head_views(views)) return 1;
  static FilterWorkspace workspace;
  for (int k = 0; k < kSrlStateCount; ++k) {
    const HeadView* first[3] = {&views[0], &views[5], &views[0]};
    const std::int32_t count[3] = {5, 5, kLoopHeadViews};
    for (int set = 0; set < 3; ++set) {
      HeadChoice choice{};
      if (choose_head(states[k].filter, first[set], count[set], &workspace, &choice) != Status::ok) return 1;
      g_sink = choice.view;
    }
  }
  return 0;
}

}  // namespace

int run_srl(const char* mode, const char* path) {
  const bool list = std::strcmp(mode, "srl_list") == 0, stages = std::strcmp(mode, "srl_stages") == 0;
  const bool head = std::strcmp(mode, "srl_head") == 0;
  if (!list && !stages && !head && std::strcmp(mode, "srl_steps") != 0) return -1;
  static SrlState states[kSrlStateCount];
  if (list) {
    if (srl_build_states(states) != 0) return 1;
    std::FILE* out = std::fopen(path, "wb");
    if (out == nullptr || std::fwrite(states, sizeof states, 1, out) != 1 || std::fclose(out) != 0) {
      std::fprintf(stderr, "cycle_harness: cannot write %s\n", path);
      return 1;
    }
    std::printf("phase function scenario state pose kind lambda_mm zeta_deg tested in_lambda in_both exps "
                "nonzero replaced\n");
    srl_measure(true, true, states);
    srl_measure(false, true, states);
    return 0;
  }
  std::FILE* in = std::fopen(path, "rb");
  const bool read = in != nullptr && std::fread(states, sizeof states, 1, in) == 1;
  if (in != nullptr) std::fclose(in);
  if (!read) {
    std::fprintf(stderr, "cycle_harness: cannot read %s (made by srl_list)\n", path);
    return 1;
  }
  if (head) return srl_head(states);
  srl_measure(stages, false, states);
  return 0;
}

}  // namespace bench
}  // namespace turf
