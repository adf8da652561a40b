// Google Benchmark: the wall/line step (thesis sec. 2.3) on corpus frames
// (build/corpus.pack: make build/corpus.pack), the core against the double
// reference (the edge points, the Hough) and, on the host, against OpenCV's cv::HoughLinesPointSet on the
// same edge points at the same resolution. Every benchmark runs over the same
// frames per iteration (every 10th corpus frame: 271) and reports the time per
// frame ("per_frame") and votes (90 a point) per second. Target cycles come
// from `make cycles`.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "corpus_ready.hpp"
#include "frame_pack.hpp"
#include "reference/lines.hpp"
#include "turf/lines.hpp"

#if defined(TURF_BENCH_OPENCV)
#include <opencv2/imgproc.hpp>
#endif

namespace {

using namespace turf;

constexpr const char* kPackPath = "build/corpus.pack";
constexpr std::uint32_t kFrameStride = 10;  // the frames of the core's cycle counts (make cycles)

struct CorpusFrame {
  Frame frame;
  CameraModel model;
  CameraTransform transform;
  FieldMask field;    // the core's
  EdgePoints points;  // the core's, with the default rules
  HoughPeak peaks[kPolarities];  // hough_transform_windowed's (the default)
  // The core's segments of the peaks and their observations (extract_lines' order).
  int segments = 0;
  LineSegment segment[kPolarities];
  LineObservation observation[kPolarities];
  LineResult result;  // extract_lines' (pair_edges' input)
};

// The frames and their edge points in every form, made once.
struct Corpus {
  bool ok = false;
  std::vector<std::unique_ptr<CorpusFrame>> frames;
  std::vector<std::vector<ref::EdgePointD>> ref_points;  // the core's points, exactly
#if defined(TURF_BENCH_OPENCV)
  std::vector<std::vector<cv::Point2f>> cv_points[kPolarities];  // x/256, y/256 pixels, per polarity
#endif
  long points = 0;
};

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    auto scratch = std::make_unique<EdgeWorkspace>();
    auto hough = std::make_unique<HoughWorkspace>();
    auto lines = std::make_unique<LineWorkspace>();
    const auto keep = [&](std::uint32_t, const bench::PackedFrame& f, const CameraModel& model,
                          const CameraTransform& transform) {
      auto cf = std::make_unique<CorpusFrame>();
      if (make_field_mask(f.frame, &cf->field) != Status::ok ||
          extract_edge_points(f.frame, cf->field, kDefaultLineParams, scratch.get(), &cf->points) != Status::ok ||
          hough_transform_windowed(f.frame, cf->points, hough.get(), cf->peaks) != Status::ok) {
        return false;
      }
      for (int p = 0; p < kPolarities; ++p) {
        LineSegment& seg = cf->segment[cf->segments];
        if (segment_from_peak(cf->points, static_cast<Polarity>(p), cf->peaks[p], kDefaultLineParams, &seg) !=
            Status::ok) {
          continue;
        }
        if (observe_segment(seg, transform, model, kDefaultLineParams, &cf->observation[cf->segments]) ==
            Status::invalid_argument) {
          return false;
        }
        ++cf->segments;
      }
      if (extract_lines(f.frame, transform, model, kDefaultLineParams, lines.get(), &cf->result) != Status::ok) {
        return false;
      }
      cf->frame = f.frame;
      cf->model = model;
      cf->transform = transform;
      out.points += cf->points.count;
      out.ref_points.push_back(ref::from_core(cf->points));
#if defined(TURF_BENCH_OPENCV)
      for (auto& v : out.cv_points) v.emplace_back();
      for (int k = 0; k < cf->points.count; ++k) {
        const EdgePoint& e = cf->points.points[k];
        out.cv_points[static_cast<int>(e.polarity)].back().emplace_back(static_cast<float>(e.x) / 256.0f,
                                                                        static_cast<float>(e.y) / 256.0f);
      }
#endif
      out.frames.push_back(std::move(cf));
      return true;
    };
    out.ok = bench::read_corpus(kPackPath, kFrameStride, keep) && !out.frames.empty();
    return out;
  }();
  return c;
}

// Per iteration: every frame once. Counters: time per frame, votes (90 a point) per second.
bool start(benchmark::State& state, const Corpus& c) { return bench::corpus_ready(state, c.ok); }
void finish(benchmark::State& state, const Corpus& c) {
  const double frames = static_cast<double>(c.frames.size());
  state.counters["per_frame"] = benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
  state.counters["votes"] = benchmark::Counter(static_cast<double>(c.points) * kHoughAngles,
                                               benchmark::Counter::kIsIterationInvariantRate);
  state.counters["frames"] = frames;
}

// `step` on every frame, with the counters above.
template <typename Step>
void time_lines(benchmark::State& state, Step step) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  bench::time_frames(state, c, step);
  finish(state, c);
}

// The step's first two stages alone (sec. 2.3.1-2.3.3 (1)): the field mask
// of a frame, and the edge points from the frame and its mask.
void BM_lines_make_field_mask(benchmark::State& state) {
  auto field = std::make_unique<FieldMask>();
  time_lines(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(make_field_mask(f.frame, field.get()));
    benchmark::DoNotOptimize(field->bits[0][0]);
  });
}
BENCHMARK(BM_lines_make_field_mask);

void BM_lines_extract_edge_points(benchmark::State& state) {
  auto scratch = std::make_unique<EdgeWorkspace>();
  auto points = std::make_unique<EdgePoints>();
  time_lines(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(extract_edge_points(f.frame, f.field, kDefaultLineParams, scratch.get(), points.get()));
    benchmark::DoNotOptimize(points->count);
  });
}
BENCHMARK(BM_lines_extract_edge_points);

// The reference's edge points from the frame (its own field test included).
void BM_lines_ref_edge_points(benchmark::State& state) {
  time_lines(state, [](const CorpusFrame& f) {
    const std::vector<ref::EdgePointD> points = ref::edge_points(f.frame, kDefaultLineParams, ref::Flavour::reference);
    benchmark::DoNotOptimize(points.data());
  });
}
BENCHMARK(BM_lines_ref_edge_points);

// The stages after the Hough, each on the core's input of the frame: the
// segments of both peaks, the observation of each segment, its kind by the
// band (sec. 2.3.4-2.3.5, 4.3.1; the default rules).
void BM_lines_segment_from_peak(benchmark::State& state) {
  LineSegment seg{};
  time_lines(state, [&](const CorpusFrame& f) {
    for (int p = 0; p < kPolarities; ++p) {
      benchmark::DoNotOptimize(
          segment_from_peak(f.points, static_cast<Polarity>(p), f.peaks[p], kDefaultLineParams, &seg));
    }
    benchmark::DoNotOptimize(seg.reliability);
  });
}
BENCHMARK(BM_lines_segment_from_peak);

// `step(frame, k)` on each of a frame's segments k, every frame.
template <typename SegmentStep>
void time_segments(benchmark::State& state, SegmentStep step) {
  time_lines(state, [&](const CorpusFrame& f) {
    for (int k = 0; k < f.segments; ++k) step(f, k);
  });
}

void BM_lines_observe_segment(benchmark::State& state) {
  LineObservation o{};
  time_segments(state, [&](const CorpusFrame& f, int k) {
    benchmark::DoNotOptimize(observe_segment(f.segment[k], f.transform, f.model, kDefaultLineParams, &o));
    benchmark::DoNotOptimize(o.status);
  });
}
BENCHMARK(BM_lines_observe_segment);

void BM_lines_classify_band(benchmark::State& state) {
  LineSegment seg{};
  time_segments(state, [&](const CorpusFrame& f, int k) {
    seg = f.segment[k];
    benchmark::DoNotOptimize(classify_band(f.field, f.transform, f.model, f.observation[k], &seg));
    benchmark::DoNotOptimize(seg.kind);
  });
}
BENCHMARK(BM_lines_classify_band);

// The painted pair of a frame's segments (docs/lines.md, "One reading a painted line").
void BM_lines_pair_edges(benchmark::State& state) {
  PaintedLine painted{};
  time_lines(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(pair_edges(f.result, &painted));
    benchmark::DoNotOptimize(painted.paired);
  });
}
BENCHMARK(BM_lines_pair_edges);

// Either Hough over every frame's points.
template <typename Hough>
void time_hough(benchmark::State& state, Hough hough) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  auto workspace = std::make_unique<HoughWorkspace>();
  HoughPeak peaks[kPolarities];
  for (auto _ : state) {
    for (const auto& f : c.frames) {
      benchmark::DoNotOptimize(hough(*f, workspace.get(), peaks));
      benchmark::DoNotOptimize(peaks);
    }
  }
  finish(state, c);
}

// The thesis's Hough (HoughRule::full).
void BM_lines_hough_transform(benchmark::State& state) {
  time_hough(state, [](const CorpusFrame& f, HoughWorkspace* w, HoughPeak* peaks) {
    return hough_transform(f.points, w, peaks);
  });
}
BENCHMARK(BM_lines_hough_transform);

// The default Hough (HoughRule::windowed), on the same points.
void BM_lines_hough_transform_windowed(benchmark::State& state) {
  time_hough(state, [](const CorpusFrame& f, HoughWorkspace* w, HoughPeak* peaks) {
    return hough_transform_windowed(f.frame, f.points, w, peaks);
  });
}
BENCHMARK(BM_lines_hough_transform_windowed);

void BM_lines_extract_lines(benchmark::State& state) {
  auto workspace = std::make_unique<LineWorkspace>();
  auto result = std::make_unique<LineResult>();
  time_lines(state, [&](const CorpusFrame& f) {
    benchmark::DoNotOptimize(extract_lines(f.frame, f.transform, f.model, kDefaultLineParams, workspace.get(),
                                           result.get()));
    benchmark::DoNotOptimize(result->count);
  });
}
BENCHMARK(BM_lines_extract_lines);

void ref_hough(benchmark::State& state, ref::Flavour flavour) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  for (auto _ : state) {
    for (const auto& points : c.ref_points) {
      const ref::Hough h = ref::hough(points, flavour);
      benchmark::DoNotOptimize(h.peaks[0].votes + h.peaks[1].votes);
    }
  }
  finish(state, c);
}
// The q14 table, as the thesis's 0.3 s version and the core.
void BM_lines_ref_hough_table(benchmark::State& state) { ref_hough(state, ref::Flavour::reference); }
BENCHMARK(BM_lines_ref_hough_table);
// libm cos and sin for every vote, as the thesis's 1.0 s version.
void BM_lines_ref_hough_libm(benchmark::State& state) { ref_hough(state, ref::Flavour::ideal); }
BENCHMARK(BM_lines_ref_hough_libm);

#if defined(TURF_BENCH_OPENCV)
// The same points, one call per polarity (lines_max 1: the peak), theta_m =
// 2m deg for m = 0..89 (max_theta pi is excluded), rho in whole pixels over
// [kHoughRhoMin, kHoughRhoMax], threshold 1.
void BM_lines_opencv_hough(benchmark::State& state) {
  const Corpus& c = corpus();
  if (!start(state, c)) return;
  constexpr double kPi = 3.14159265358979323846;
  std::vector<cv::Vec3d> lines;
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.frames.size(); ++i) {
      for (const auto& polarity : c.cv_points) {
        if (polarity[i].empty()) continue;  // OpenCV rejects an empty point set; ours just finds no peak
        cv::HoughLinesPointSet(polarity[i], lines, 1, 1, kHoughRhoMin, kHoughRhoMax, 1.0, 0.0, kPi, 2.0 * kPi / 180.0);
        benchmark::DoNotOptimize(lines.data());
      }
    }
  }
  finish(state, c);
}
BENCHMARK(BM_lines_opencv_hough);
#endif

}  // namespace
