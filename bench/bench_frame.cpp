// Google Benchmark: one call a frame (turf/process_frame.hpp) over the frames
// of the cycle counts (every 10th frame of build/corpus.pack: 271), as the
// target program runs them (src/target/firmware.cpp): the filter starts
// uniform (seed 1) with the library's parameters, each call walks the
// program's fixed step (60 mm forward, turning 5 deg alternately left and
// right), the frame's wall/line and landmark readings are weighed. Each
// iteration runs all the frames from the uniform start again and reports the
// time per frame ("per_frame"); lenser: the same with `line_reset = lenser`.
// The core alone: process_frame has no double peer (its stages are
// benchmarked against theirs in bench_lines, bench_robots, bench_landmarks and
// bench_localization). Target cycles come from `make cycles`
// (bench/frame_cycles).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "corpus_ready.hpp"
#include "frame_pack.hpp"
#include "turf/process_frame.hpp"

namespace {

using namespace turf;

constexpr const char* kPackPath = "build/corpus.pack";
constexpr std::uint32_t kFrameStride = 10;  // the frames of `make cycles`

struct Call {
  Frame frame;
  FrameInput input;
  int settings;  // into Frames::settings: [CameraKind]
};

struct Frames {
  bool ok = false;
  std::vector<std::unique_ptr<Call>> calls;
  FrameSettings settings[2];
};

const Frames& frames() {
  static const Frames c = [] {
    Frames out;
    if (make_frame_settings(CameraKind::pinhole, &out.settings[0]) != Status::ok ||
        make_frame_settings(CameraKind::thesis, &out.settings[1]) != Status::ok) {
      return out;
    }
    const auto keep = [&](std::uint32_t, const bench::PackedFrame& f, const CameraModel&, const CameraTransform&) {
      auto call = std::make_unique<Call>();
      call->frame = f.frame;
      call->input.head = f.head();
      call->input.legs = f.legs;
      const bool left = out.calls.size() % 2 == 0;
      call->input.odometry = Odometry{0, 60 * kMmOne, angle_from_deg(left ? 5 : -5)};
      call->settings = f.kind == CameraKind::thesis ? 1 : 0;
      out.calls.push_back(std::move(call));
      return true;
    };
    out.ok = bench::read_corpus(kPackPath, kFrameStride, keep) && !out.calls.empty();
    return out;
  }();
  return c;
}

void run_frames(benchmark::State& state, ResetRule line_reset) {
  const Frames& f = frames();
  if (!bench::corpus_ready(state, f.ok)) return;
  FilterParams params = kDefaultFilterParams;
  params.line_reset = line_reset;
  auto start = std::make_unique<ParticleFilter>();
  if (init_uniform(1, params, start.get()) != Status::ok) {
    state.SkipWithError("init_uniform refused the parameters");
    return;
  }
  auto filter = std::make_unique<ParticleFilter>();
  auto workspace = std::make_unique<FrameWorkspace>();
  auto result = std::make_unique<FrameResult>();
  for (auto _ : state) {
    *filter = *start;
    for (const auto& call : f.calls) {
      const Status s = process_frame(call->frame, call->input, f.settings[call->settings], filter.get(),
                                     workspace.get(), result.get());
      if (s != Status::ok && s != Status::domain_error) {
        state.SkipWithError("process_frame refused a corpus frame");
        return;
      }
      benchmark::DoNotOptimize(result->step.estimate);
    }
  }
  const double calls = static_cast<double>(f.calls.size());
  state.counters["per_frame"] =
      benchmark::Counter(calls, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["frames"] = calls;
}

void BM_frame_process_frame(benchmark::State& state) { run_frames(state, kDefaultFilterParams.line_reset); }
void BM_frame_process_frame_lenser(benchmark::State& state) { run_frames(state, ResetRule::lenser); }

BENCHMARK(BM_frame_process_frame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_frame_process_frame_lenser)->Unit(benchmark::kMillisecond);

}  // namespace
