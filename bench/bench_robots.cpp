// Google Benchmark: the robot step (thesis sec. 2.4) on corpus frames
// (build/corpus.pack: make build/corpus.pack), the core against the double
// reference (src/reference/robots.hpp) stage by stage on the same input. The
// frames are those of the step's cycle counts (make cycles, bench/robots_cycles):
// every 10th corpus frame and every frame in which the core finds a robot, in
// index order. Each stage's input is the core's previous stage's output (as in
// tests/test_robots_differential.cpp), so core and reference do the same work:
//   median_filter   the frame                  -> the three planes
//   find_stickers   the core's planes          -> the robots' blobs and centres
//   search_foot     the core's planes, blobs   -> the 41 searches of each blob
//                   and phi (image_tilt)
//   observe_foot    the core's searches        -> each robot's foot on the
//                   (the reference's own)         field
// and the whole step: turf::extract_robots against the reference's three
// stages in a row (median, stickers, a search per blob the reference finds;
// the observation, ~1 % of the core's step, is left out). Per iteration
// every frame once; "per_frame" (and "per_search") is the time of one. Target
// cycles come from `make cycles`.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "corpus_ready.hpp"
#include "frame_pack.hpp"
#include "reference/robots.hpp"
#include "turf/robots.hpp"

namespace {

using namespace turf;

constexpr const char* kPackPath = "build/corpus.pack";
constexpr std::uint32_t kFrameStride = 10;  // plus every frame with a robot (bench/robots_cycles)

struct CorpusFrame {
  Frame frame;
  CameraModel model;
  CameraTransform transform;
  Angle phi;           // image_tilt of the transform
  double phi_deg;      // the same, for the reference
  RobotPlanes planes;  // the core's median
  StickerBlobs blobs;  // the core's stickers
  FootSearch searches[kMaxRobots];  // the core's search of each blob
  // The reference's search of each of the core's blobs and its transform, for its observation.
  ref::SearchD ref_searches[kMaxRobots];
  ref::Transform exact;
  CameraKind kind;
};

struct Corpus {
  bool ok = false;
  std::vector<std::unique_ptr<CorpusFrame>> frames;
  std::vector<ref::Planes> ref_planes;  // the core's planes, exactly
  long searches = 0;                    // the core's blobs, one search each
};

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    auto workspace = std::make_unique<RobotWorkspace>();
    auto result = std::make_unique<RobotResult>();
    const auto keep = [&](std::uint32_t i, const bench::PackedFrame& f, const CameraModel& model,
                          const CameraTransform& transform) {
      if (extract_robots(f.frame, transform, model, kDefaultFootRule, workspace.get(), result.get()) != Status::ok) {
        return false;
      }
      if (i % kFrameStride != 0 && result->count == 0) return true;
      auto cf = std::make_unique<CorpusFrame>();
      cf->model = model;
      cf->transform = transform;
      if (image_tilt(cf->transform, &cf->phi) != Status::ok || median_filter(f.frame, &cf->planes) != Status::ok ||
          find_stickers(cf->planes, &workspace->stickers, &cf->blobs) != Status::ok) {
        std::fprintf(stderr, "%s: frame %u: no image tilt\n", kPackPath, i);
        return false;
      }
      for (int b = 0; b < cf->blobs.count; ++b) {
        const StickerBlob& blob = cf->blobs.blobs[b];
        if (search_foot(f.frame, cf->planes, blob, cf->phi, &cf->searches[b]) != Status::ok) return false;
      }
      if (ref::camera_transform(kErs1100, f.head(), f.legs, &cf->exact) != Status::ok) return false;
      cf->kind = f.kind;
      cf->frame = f.frame;
      cf->phi_deg = cf->phi.signed_bam() * (360.0 / 4294967296.0);
      out.searches += cf->blobs.count;
      out.ref_planes.push_back(ref::from_core(cf->planes));
      for (int b = 0; b < cf->blobs.count; ++b) {
        const StickerBlob& blob = cf->blobs.blobs[b];
        cf->ref_searches[b] =
            ref::search_foot(f.frame, out.ref_planes.back(), blob.centre_x / 256.0, blob.centre_y / 256.0, cf->phi_deg);
      }
      out.frames.push_back(std::move(cf));
      return true;
    };
    out.ok = bench::read_corpus(kPackPath, 1, keep) && !out.frames.empty();
    return out;
  }();
  return c;
}

bool start(benchmark::State& state, const Corpus& c) { return bench::corpus_ready(state, c.ok); }
void finish(benchmark::State& state, const Corpus& c, bool per_search = false) {
  const double frames = static_cast<double>(c.frames.size());
  const auto time_of_one = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
  state.counters["per_frame"] = benchmark::Counter(frames, time_of_one);
  if (per_search) state.counters["per_search"] = benchmark::Counter(static_cast<double>(c.searches), time_of_one);
  state.counters["frames"] = frames;
}

void BM_robots_median_filter(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  auto planes = std::make_unique<RobotPlanes>();
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      benchmark::DoNotOptimize(median_filter(f->frame, planes.get()));
      benchmark::DoNotOptimize(planes->c[0][0]);
    }
  }
  finish(state, c);
}
BENCHMARK(BM_robots_median_filter);

void BM_robots_ref_median_filter(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      const ref::Planes p = ref::median_filter(f->frame);
      benchmark::DoNotOptimize(p[0][0]);
    }
  }
  finish(state, c);
}
BENCHMARK(BM_robots_ref_median_filter);

void BM_robots_find_stickers(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  auto workspace = std::make_unique<StickerWorkspace>();
  StickerBlobs blobs{};
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      benchmark::DoNotOptimize(find_stickers(f->planes, workspace.get(), &blobs));
      benchmark::DoNotOptimize(blobs.count);
    }
  }
  finish(state, c);
}
BENCHMARK(BM_robots_find_stickers);

void BM_robots_ref_find_stickers(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (const auto& p : c.ref_planes) {
      const std::vector<ref::BlobD> blobs = ref::find_stickers(p);
      benchmark::DoNotOptimize(blobs.size());
    }
  }
  finish(state, c);
}
BENCHMARK(BM_robots_ref_find_stickers);

void BM_robots_search_foot(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  auto search = std::make_unique<FootSearch>();
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      for (int i = 0; i < f->blobs.count; ++i) {
        benchmark::DoNotOptimize(search_foot(f->frame, f->planes, f->blobs.blobs[i], f->phi, search.get()));
        benchmark::DoNotOptimize(search->chosen);
      }
    }
  }
  finish(state, c, true);
}
BENCHMARK(BM_robots_search_foot);

// `step(frame, i)` on each robot i of every frame, with the per-search counter.
template <typename RobotStep>
void time_robots(benchmark::State& state, RobotStep step) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      for (int i = 0; i < f->blobs.count; ++i) step(*f, i);
    }
  }
  finish(state, c, true);
}

// The observation alone: each of the frame's searches through the camera
// geometry (sec. 3.5, the default rule).
void BM_robots_observe_foot(benchmark::State& state) {
  RobotObservation o{};
  time_robots(state, [&](const CorpusFrame& f, int i) {
    benchmark::DoNotOptimize(observe_foot(f.searches[i], kDefaultFootRule, f.transform, f.model, &o));
    benchmark::DoNotOptimize(o.status);
  });
}
BENCHMARK(BM_robots_observe_foot);

void BM_robots_ref_observe_foot(benchmark::State& state) {
  time_robots(state, [](const CorpusFrame& f, int i) {
    const ref::FootObservationD o =
        ref::observe_foot(f.ref_searches[i], kDefaultFootRule, f.exact, kErs1100Camera, f.kind);
    benchmark::DoNotOptimize(o.distance_mm);
  });
}
BENCHMARK(BM_robots_ref_observe_foot);

void BM_robots_ref_search_foot(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (std::size_t k = 0; k < c.frames.size(); ++k) {
      const CorpusFrame& f = *c.frames[k];
      for (int i = 0; i < f.blobs.count; ++i) {
        const StickerBlob& b = f.blobs.blobs[i];
        const ref::SearchD s =
            ref::search_foot(f.frame, c.ref_planes[k], b.centre_x / 256.0, b.centre_y / 256.0, f.phi_deg);
        benchmark::DoNotOptimize(s.chosen);
      }
    }
  }
  finish(state, c, true);
}
BENCHMARK(BM_robots_ref_search_foot);

void BM_robots_extract_robots(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  auto workspace = std::make_unique<RobotWorkspace>();
  auto result = std::make_unique<RobotResult>();
  bench::time_frames(state, c, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(extract_robots(f.frame, f.transform, f.model, kDefaultFootRule, workspace.get(),
                                            result.get()));
    benchmark::DoNotOptimize(result->count);
  });
  finish(state, c);
}
BENCHMARK(BM_robots_extract_robots);

// The reference's stages in a row, each on its own output: median, stickers,
// one search per blob it finds.
void BM_robots_ref_stages(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      const ref::Planes p = ref::median_filter(f->frame);
      for (const ref::BlobD& b : ref::find_stickers(p)) {
        const ref::SearchD s = ref::search_foot(f->frame, p, b.centre_x, b.centre_y, f->phi_deg);
        benchmark::DoNotOptimize(s.chosen);
      }
    }
  }
  finish(state, c);
}
BENCHMARK(BM_robots_ref_stages);

}  // namespace
