// Google Benchmark: the landmark step (thesis sec. 4.3, docs/landmarks.md) on
// the corpus frames in which the core finds a landmark pillar
// (build/corpus.pack: make build/corpus.pack; in index order), the core
// against the double reference (src/reference/landmarks.hpp) on the same
// frames and camera readings:
//   extract_landmarks      turf::extract_landmarks (blobs, pairs, measurement)
//   ref_extract_landmarks  ref::extract_landmarks (flood fill, the same pair
//                          rules, the geometry in double; the height rule)
//   find_colour_blobs      the first stage alone, core and reference
//   pair_landmarks         the second alone: the frame's blobs paired along
//                          its image tilt
//   measure_landmark       the third alone: each of the frame's pairs measured
// Per iteration every frame once; "per_frame" is the time of one. Target
// cycles come from `make cycles` (bench/landmarks_cycles).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "corpus_ready.hpp"
#include "frame_pack.hpp"
#include "reference/landmarks.hpp"
#include "turf/landmarks.hpp"

namespace {

using namespace turf;

constexpr const char* kPackPath = "build/corpus.pack";

struct CorpusFrame {
  Frame frame;
  CameraKind kind;
  CameraModel model;
  CameraTransform transform;
  ref::Transform exact;  // the reference's transform of the same reading
  // The core's stages' inputs: the blobs, the image tilt, the pairs before measurement.
  ColourBlobs blobs;
  Angle phi;
  LandmarkSightings pairs;
};

struct Corpus {
  bool ok = false;
  std::vector<std::unique_ptr<CorpusFrame>> frames;
  long sightings = 0;  // the core's, in those frames
};

// The core's step, to choose the frames.
struct Step {
  ColourWorkspace workspace;
  LandmarkResult result;
};

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    auto step = std::make_unique<Step>();
    const auto keep = [&](std::uint32_t, const bench::PackedFrame& f, const CameraModel& model,
                          const CameraTransform& transform) {
      const LandmarkSightings& found = step->result.sightings;
      if (extract_landmarks(f.frame, transform, model, &step->workspace, &step->result) != Status::ok) return false;
      if (found.count == 0) return true;
      auto cf = std::make_unique<CorpusFrame>();
      if (ref::camera_transform(kErs1100, f.head(), f.legs, &cf->exact) != Status::ok) return false;
      cf->blobs = step->result.blobs;
      if (image_tilt(transform, &cf->phi) != Status::ok) return false;
      if (pair_landmarks(cf->blobs, cf->phi, &cf->pairs) != Status::ok) return false;
      cf->frame = f.frame;
      cf->kind = f.kind;
      cf->model = model;
      cf->transform = transform;
      out.sightings += found.count;
      out.frames.push_back(std::move(cf));
      return true;
    };
    out.ok = bench::read_corpus(kPackPath, 1, keep) && !out.frames.empty();
    return out;
  }();
  return c;
}

void finish(benchmark::State& state, const Corpus& c) {
  const double frames = static_cast<double>(c.frames.size());
  state.counters["per_frame"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["frames"] = frames;
  state.counters["sightings"] = static_cast<double>(c.sightings);
}

// `step` on every frame, with the counters above.
template <typename FrameStep>
void time_landmarks(benchmark::State& state, FrameStep step) {
  const Corpus& c = corpus();
  if (!bench::corpus_ready(state, c.ok)) return;
  bench::time_frames(state, c, step);
  finish(state, c);
}

void BM_landmarks_extract_landmarks(benchmark::State& state) {
  auto step = std::make_unique<Step>();
  time_landmarks(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(extract_landmarks(f.frame, f.transform, f.model, &step->workspace, &step->result));
    benchmark::DoNotOptimize(step->result.sightings.count);
  });
}
BENCHMARK(BM_landmarks_extract_landmarks);

void BM_landmarks_ref_extract_landmarks(benchmark::State& state) {
  time_landmarks(state, [](const CorpusFrame& f) {
    const ref::LandmarksD d = ref::extract_landmarks(f.frame, f.exact, kErs1100Camera, f.kind);
    benchmark::DoNotOptimize(d.sightings.sightings.size());
  });
}
BENCHMARK(BM_landmarks_ref_extract_landmarks);

// The step's first stage alone: the colour blobs of a frame (run-length runs
// and union-find in the core, a flood fill in the reference).
void BM_landmarks_find_colour_blobs(benchmark::State& state) {
  auto step = std::make_unique<Step>();
  auto blobs = std::make_unique<ColourBlobs>();
  time_landmarks(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(find_colour_blobs(f.frame, &step->workspace, blobs.get()));
    benchmark::DoNotOptimize(blobs->count);
  });
}
BENCHMARK(BM_landmarks_find_colour_blobs);

void BM_landmarks_ref_find_colour_blobs(benchmark::State& state) {
  time_landmarks(state, [](const CorpusFrame& f) {
    const ref::ColourBlobsD d = ref::find_colour_blobs(f.frame);
    benchmark::DoNotOptimize(d.blobs.size());
  });
}
BENCHMARK(BM_landmarks_ref_find_colour_blobs);

// The second stage alone: the frame's blobs paired along its image tilt.
void BM_landmarks_pair_landmarks(benchmark::State& state) {
  auto sightings = std::make_unique<LandmarkSightings>();
  time_landmarks(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(pair_landmarks(f.blobs, f.phi, sightings.get()));
    benchmark::DoNotOptimize(sightings->count);
  });
}
BENCHMARK(BM_landmarks_pair_landmarks);

// The third alone: each of the frame's pairs measured (on a copy of them).
void BM_landmarks_measure_landmark(benchmark::State& state) {
  auto pairs = std::make_unique<LandmarkSightings>();
  time_landmarks(state, [&](const CorpusFrame& f) {
    *pairs = f.pairs;
    for (std::int32_t i = 0; i < pairs->count; ++i) {
      benchmark::DoNotOptimize(measure_landmark(f.transform, f.model, &pairs->sightings[i]));
    }
    benchmark::DoNotOptimize(pairs->sightings[0].reading.distance);
  });
}
BENCHMARK(BM_landmarks_measure_landmark);

}  // namespace
