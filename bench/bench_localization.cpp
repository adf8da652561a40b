// Google Benchmark: Sensor Resetting Localization (turf/localization.hpp, thesis
// ch. 4), the core against the double reference (src/reference/localization.hpp)
// stage by stage, on two of the cycle counts' filter states (bench/srl_states.hpp:
// state 0 "uniform" and state 16 "converged", both from true pose A, 400
// particles) and the readings of that pose after one more step:
//   predict              the state                          (ref::predict)
//   weigh_line, by kind  the predicted state; wall, line,   (ref::line_likelihood per
//                        unknown (the wall's reading)        particle, Cutoff::exponent16, + ref::weigh)
//   weigh_landmark       the predicted state                (ref::landmark_likelihood + ref::weigh)
//   normalize_replace    the state the unknown weigh left   (weights to sum 1 +
//                        (normalize_weights + replace_particles) ref::resample_indices + the poses gathered)
//   estimate             that state, normalized             (ref::estimate)
//   step                 srl_step with the unknown reading  (ref::srl_step, the same reading)
//                        from the state
// The reference gets the core's state converted exactly (ref::from_core; weights
// w / sum). Every iteration first restores its input (a copy of the filter: about
// 0.1 us of a stage's time on the host; the same for both sides), except estimate,
// which changes nothing. Target cycles come from `make cycles` (bench/srl_cycles).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "reference/localization.hpp"
#include "srl_states.hpp"
#include "turf/localization.hpp"

namespace {

using namespace turf;

constexpr int kScenarioStates[] = {0, 16};  // bench/srl_states.hpp: uniform, converged (true pose A)
constexpr const char* kScenarioNames[] = {"uniform", "converged"};

struct Scenario {
  bool ok = false;
  ParticleFilter start{}, predicted{}, weighed{}, normalized{};  // core: before predict, after it, after the unknown weigh, after normalize
  ref::Filter ref_start, ref_predicted, ref_weighed;
  LineReading lines[3]{};  // wall, line, unknown (the wall's)
  LandmarkReading landmark{};
  ref::LineReadingD ref_lines[3]{};
  ref::LandmarkReadingD ref_landmark{};
};

ref::Filter to_ref(const ParticleFilter& f) {
  ref::Filter r;
  double total = 0;
  for (const Particle& p : f.particles) total += p.weight;
  for (const Particle& p : f.particles) {
    r.poses.push_back(ref::from_core(p.pose));
    r.weights.push_back(total > 0 ? p.weight / total : 0.0);
  }
  r.rng = f.rng;
  r.params = f.params;
  r.resets = f.resets;
  return r;
}

const Scenario& scenario(int i) {
  static const auto all = [] {
    auto out = std::make_unique<Scenario[]>(2);
    auto state = std::make_unique<bench::SrlState>();
    auto workspace = std::make_unique<FilterWorkspace>();
    for (int k = 0; k < 2; ++k) {
      Scenario& s = out[k];
      if (!bench::srl_build_state(kScenarioStates[k], state.get(), workspace.get())) continue;
      const bench::SrlPose& p = bench::kSrlPoses[state->pose];
      const Pose truth = bench::srl_walk(state->truth, kDefaultFilterParams);
      s.lines[0] = bench::srl_line_reading(truth, p.wall, LineKind::wall);
      s.lines[1] = bench::srl_line_reading(truth, p.line, LineKind::line);
      s.lines[2] = bench::srl_line_reading(truth, p.wall, LineKind::unknown);
      s.landmark = bench::srl_landmark_reading(truth, p.landmark);
      for (int j = 0; j < 3; ++j) s.ref_lines[j] = ref::from_core(s.lines[j]);
      s.ref_landmark = ref::from_core(s.landmark);
      s.start = state->filter;
      s.predicted = s.start;
      WeighResult w{};
      if (predict(bench::kSrlOdometry, &s.predicted) != Status::ok) continue;
      s.weighed = s.predicted;
      if (weigh_line(s.lines[2], &s.weighed, workspace.get(), &w) != Status::ok || w.nonzero == 0) continue;
      s.normalized = s.weighed;
      if (normalize_weights(&s.normalized) != Status::ok) continue;
      s.ref_start = to_ref(s.start);
      s.ref_predicted = to_ref(s.predicted);
      s.ref_weighed = to_ref(s.weighed);
      s.ok = true;
    }
    return out;
  }();
  return all[static_cast<std::size_t>(i)];
}

bool ready(benchmark::State& state, const Scenario& s) {
  if (!s.ok) state.SkipWithError("the SRL state could not be built");
  return s.ok;
}

// ------------------------------------------------------------------ predict

void core_predict(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  auto f = std::make_unique<ParticleFilter>();
  for (auto _ : state) {
    *f = s.start;
    benchmark::DoNotOptimize(predict(bench::kSrlOdometry, f.get()));
    benchmark::ClobberMemory();
  }
}

void ref_predict(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  ref::Filter f = s.ref_start;
  for (auto _ : state) {
    f.poses = s.ref_start.poses;
    f.rng = s.ref_start.rng;
    ref::predict(bench::kSrlOdometry, &f);
    benchmark::DoNotOptimize(f.poses.data());
    benchmark::ClobberMemory();
  }
}

// ------------------------------------------------------------------ weigh

// The core's weigh of the predicted state by `weigh(filter, workspace, result)`.
template <typename Weigh>
void core_weigh(benchmark::State& state, const Scenario& s, Weigh weigh) {
  auto f = std::make_unique<ParticleFilter>();
  auto workspace = std::make_unique<FilterWorkspace>();
  for (auto _ : state) {
    *f = s.predicted;
    WeighResult w{};
    benchmark::DoNotOptimize(weigh(f.get(), workspace.get(), &w));
    benchmark::DoNotOptimize(w);
    benchmark::ClobberMemory();
  }
}

void core_weigh_line(benchmark::State& state, int k, int kind) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  core_weigh(state, s, [&](ParticleFilter* f, FilterWorkspace* ws, WeighResult* w) {
    return weigh_line(s.lines[kind], f, ws, w);
  });
}

// The reference's weigh: a likelihood a particle (`likelihood(pose)`), then eq. 4.2.1.
template <typename Likelihood>
void ref_weigh(benchmark::State& state, const Scenario& s, Likelihood likelihood) {
  std::vector<double> l(s.ref_predicted.poses.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < l.size(); ++i) l[i] = likelihood(s.ref_predicted.poses[i]);
    const ref::WeighD w = ref::weigh(s.ref_predicted.weights, l, 1.0);
    benchmark::DoNotOptimize(w.weights.data());
    benchmark::ClobberMemory();
  }
}

void ref_weigh_line(benchmark::State& state, int k, int kind) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  ref_weigh(state, s, [&](const ref::PoseD& pose) {
    return ref::line_likelihood(pose, s.ref_lines[kind], kDefaultFilterParams, ref::Cutoff::exponent16);
  });
}

void core_weigh_landmark(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  core_weigh(state, s, [&](ParticleFilter* f, FilterWorkspace* ws, WeighResult* w) {
    return weigh_landmark(s.landmark, f, ws, w);
  });
}

void ref_weigh_landmark(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  ref_weigh(state, s, [&](const ref::PoseD& pose) {
    return ref::landmark_likelihood(pose, s.ref_landmark, s.ref_predicted.params, ref::Cutoff::exponent16);
  });
}

// ------------------------------------------------------------------ normalize + re-place

void core_normalize_replace(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  auto f = std::make_unique<ParticleFilter>();
  auto workspace = std::make_unique<FilterWorkspace>();
  for (auto _ : state) {
    *f = s.weighed;
    benchmark::DoNotOptimize(normalize_weights(f.get()));
    benchmark::DoNotOptimize(replace_particles(f.get(), workspace.get()));
    benchmark::ClobberMemory();
  }
}

void ref_normalize_replace(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  ref::Filter f = s.ref_weighed;
  std::vector<ref::PoseD> gathered(f.poses.size());
  for (auto _ : state) {
    f.poses = s.ref_weighed.poses;
    f.weights = s.ref_weighed.weights;
    f.rng = s.ref_weighed.rng;
    double total = 0;
    for (const double w : f.weights) total += w;
    for (double& w : f.weights) w /= total;  // (4.2.2)
    const std::vector<int> idx = ref::resample_indices(f.weights, rng_next(&f.rng));
    for (std::size_t i = 0; i < idx.size(); ++i) gathered[i] = f.poses[static_cast<std::size_t>(idx[i])];
    f.poses.swap(gathered);
    f.weights.assign(f.poses.size(), 1.0 / static_cast<double>(f.poses.size()));
    benchmark::DoNotOptimize(f.poses.data());
    benchmark::ClobberMemory();
  }
}

// ------------------------------------------------------------------ estimate

void core_estimate(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  for (auto _ : state) {
    PoseEstimate e{};
    benchmark::DoNotOptimize(estimate_pose(s.normalized, &e));
    benchmark::DoNotOptimize(e);
  }
}

void ref_estimate(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  for (auto _ : state) {
    const ref::EstimateD e = ref::estimate(s.ref_weighed.poses, s.ref_weighed.weights);
    benchmark::DoNotOptimize(e);
  }
}

// ------------------------------------------------------------------ the whole step

void core_step(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  auto f = std::make_unique<ParticleFilter>();
  auto workspace = std::make_unique<FilterWorkspace>();
  StepReadings readings{};
  readings.line_count = 1;
  readings.lines[0] = s.lines[2];
  for (auto _ : state) {
    *f = s.start;
    StepResult r{};
    benchmark::DoNotOptimize(srl_step(bench::kSrlOdometry, readings, f.get(), workspace.get(), &r));
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
}

void ref_step(benchmark::State& state, int k) {
  const Scenario& s = scenario(k);
  if (!ready(state, s)) return;
  ref::Filter f = s.ref_start;
  const std::vector<ref::LineReadingD> lines = {s.ref_lines[2]};
  const std::vector<ref::LandmarkReadingD> landmarks;
  for (auto _ : state) {
    f.poses = s.ref_start.poses;
    f.weights = s.ref_start.weights;
    f.rng = s.ref_start.rng;
    f.resets = s.ref_start.resets;
    const ref::StepResultD r = ref::srl_step(bench::kSrlOdometry, lines, landmarks, &f);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
}

// Registered as srl_<stage>[_<kind>]/<scenario> and srl_ref_<stage>...: core and
// reference of a stage side by side.
const bool registered = [] {
  constexpr const char* kKinds[] = {"wall", "line", "unknown"};
  for (int k = 0; k < 2; ++k) {
    const std::string sc = std::string("/") + kScenarioNames[k];
    benchmark::RegisterBenchmark(("srl_predict" + sc).c_str(), core_predict, k);
    benchmark::RegisterBenchmark(("srl_ref_predict" + sc).c_str(), ref_predict, k);
    for (int kind = 0; kind < 3; ++kind) {
      benchmark::RegisterBenchmark((std::string("srl_weigh_line_") + kKinds[kind] + sc).c_str(), core_weigh_line, k, kind);
      benchmark::RegisterBenchmark((std::string("srl_ref_weigh_line_") + kKinds[kind] + sc).c_str(), ref_weigh_line, k,
                                   kind);
    }
    benchmark::RegisterBenchmark(("srl_weigh_landmark" + sc).c_str(), core_weigh_landmark, k);
    benchmark::RegisterBenchmark(("srl_ref_weigh_landmark" + sc).c_str(), ref_weigh_landmark, k);
    benchmark::RegisterBenchmark(("srl_normalize_replace" + sc).c_str(), core_normalize_replace, k);
    benchmark::RegisterBenchmark(("srl_ref_normalize_replace" + sc).c_str(), ref_normalize_replace, k);
    benchmark::RegisterBenchmark(("srl_estimate" + sc).c_str(), core_estimate, k);
    benchmark::RegisterBenchmark(("srl_ref_estimate" + sc).c_str(), ref_estimate, k);
    benchmark::RegisterBenchmark(("srl_step" + sc).c_str(), core_step, k);
    benchmark::RegisterBenchmark(("srl_ref_step" + sc).c_str(), ref_step, k);
  }
  return true;
}();

}  // namespace
