// Google Benchmark: the active head (turf/head.hpp, thesis sec. 7.2.1),
// choose_head against the double reference (src/reference/head.hpp) on two
// of the SRL cycle counts' filter states (bench/srl_states.hpp: state 0
// "uniform" and state 16 "converged") with the closed loop's ten views
// (bench/head_views.hpp). The reference gets the core's state converted
// exactly. Target cycles come from `make cycles` (bench/head_cycles).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "head_views.hpp"
#include "reference/head.hpp"
#include "srl_states.hpp"
#include "turf/head.hpp"

namespace {

using namespace turf;

constexpr int kStates[] = {0, 16};
constexpr const char* kStateNames[] = {"uniform", "converged"};

struct HeadScenario {
  bool ok = false;
  ParticleFilter filter{};
  HeadView views[bench::kLoopHeadViews]{};
  std::vector<ref::PoseD> poses;
  std::vector<std::uint32_t> weights;
  std::vector<ref::HeadViewD> ref_views;
};

const HeadScenario& scenario(int i) {
  static const auto all = [] {
    auto out = std::make_unique<HeadScenario[]>(2);
    auto state = std::make_unique<bench::SrlState>();
    auto workspace = std::make_unique<FilterWorkspace>();
    for (int k = 0; k < 2; ++k) {
      HeadScenario& s = out[k];
      if (!bench::srl_build_state(kStates[k], state.get(), workspace.get()) || !bench::loop_head_views(s.views)) continue;
      s.filter = state->filter;
      for (const Particle& p : s.filter.particles) s.poses.push_back(ref::from_core(p.pose)), s.weights.push_back(p.weight);
      for (const HeadView& v : s.views) s.ref_views.push_back(ref::from_core(v));
      s.ok = true;
    }
    return out;
  }();
  return all[static_cast<std::size_t>(i)];
}

void core_choose_head(benchmark::State& state, int k) {
  const HeadScenario& s = scenario(k);
  if (!s.ok) return state.SkipWithError("the SRL state could not be built");
  auto workspace = std::make_unique<FilterWorkspace>();
  HeadChoice choice{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(choose_head(s.filter, s.views, bench::kLoopHeadViews, workspace.get(), &choice));
    benchmark::DoNotOptimize(choice.view);
  }
}

void ref_choose_head(benchmark::State& state, int k) {
  const HeadScenario& s = scenario(k);
  if (!s.ok) return state.SkipWithError("the SRL state could not be built");
  for (auto _ : state) {
    const ref::HeadScoresD r = ref::choose_head(s.poses, s.weights, s.filter.params, s.ref_views);
    benchmark::DoNotOptimize(r.view);
  }
}

const bool registered = [] {
  for (int k = 0; k < 2; ++k) {
    const std::string sc = std::string("/") + kStateNames[k];
    benchmark::RegisterBenchmark(("head_choose" + sc).c_str(), core_choose_head, k);
    benchmark::RegisterBenchmark(("head_ref_choose" + sc).c_str(), ref_choose_head, k);
  }
  return true;
}();

}  // namespace
