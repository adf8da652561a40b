// The benchmarks over corpus frames (bench_lines.cpp, bench_robots.cpp): a
// benchmark without its frames is skipped with the reason, not timed empty.
#ifndef TURF_BENCH_CORPUS_READY_HPP
#define TURF_BENCH_CORPUS_READY_HPP

#include <benchmark/benchmark.h>

namespace turf {
namespace bench {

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
