// The benchmarks over corpus frames (bench_lines.cpp, bench_robots.cpp,
// bench_landmarks.cpp): the frames read with their cameras, and a benchmark
// without its frames is skipped with the reason, not timed empty.
#ifndef TURF_BENCH_CORPUS_READY_HPP
#define TURF_BENCH_CORPUS_READY_HPP

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <memory>

#include "frame_pack.hpp"
#include "turf/camera.hpp"

namespace turf {
namespace bench {

// Reads every `stride`-th frame of the pack at `path` with its camera (the
// model and transform of its reading) and hands it to
// keep(index, frame, model, transform), which returns false when the frame is
// unusable. False, with a message for a frame, when the pack cannot be read
// or a frame is unusable.
template <typename Keep>
bool read_corpus(const char* path, std::uint32_t stride, Keep keep) {
  FramePack pack;
  if (!pack.open(path)) return false;
  auto f = std::make_unique<PackedFrame>();
  for (std::uint32_t i = 0; i < pack.count(); i += stride) {
    CameraModel model{};
    CameraTransform transform{};
    if (!pack.read(i, f.get()) || make_camera_model(kErs1100Camera, f->kind, &model) != Status::ok ||
        camera_transform(kErs1100, f->head(), f->legs, &transform) != Status::ok || !keep(i, *f, model, transform)) {
      std::fprintf(stderr, "%s: frame %u unusable\n", path, i);
      return false;
    }
  }
  return true;
}

inline bool corpus_ready(benchmark::State& state, bool loaded) {
  if (!loaded) state.SkipWithError("no corpus frames (make build/corpus.pack)");
  return loaded;
}

// Times one step over every frame of a corpus: step(frame) each iteration.
template <typename Corpus, typename Step>
void time_frames(benchmark::State& state, const Corpus& corpus, Step step) {
  for (auto _ : state) {
    for (const auto& frame : corpus.frames) step(*frame);
  }
}

}  // namespace bench
}  // namespace turf

#endif  // TURF_BENCH_CORPUS_READY_HPP
