// Across machines: the core's outputs must be the same bits on x86-64, mipsel
// and big-endian mips. Each digest covers a function's results over its whole
// test grid; the values are pinned in tests/golden/digests.txt (computed on
// the host), so this test passing under qemu proves the three ISAs agree, and
// a change that moves every ISA alike fails it too.
//
// After an intended change of results, print the new digests with
//   build/host/turf_tests --gtest_filter='Golden*' --gtest_also_run_disabled_tests
// and review why they changed before updating the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "reference/numerics_grid.hpp"
#include "target/digest.hpp"
#include "turf/landmarks.hpp"
#include "turf/lines.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "turf/process_frame.hpp"
#include "turf/robots.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

struct Golden {
  const char* name;
  std::uint64_t (*compute)();
};

constexpr const char* kPinnedDigests = "tests/golden/digests.txt";

// The pinned digests, by name; false (and *error) when the file cannot be read
// or a line is not "NAME 0xDIGEST".
bool read_pinned(std::map<std::string, std::uint64_t>* out, std::string* error) {
  std::ifstream in(kPinnedDigests);
  if (!in) {
    *error = std::string("cannot read ") + kPinnedDigests;
    return false;
  }
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, value, extra;
    if (!(words >> name >> value) || (words >> extra) || value.size() != 18 || value.compare(0, 2, "0x") != 0 ||
        value.find_first_not_of("0123456789abcdef", 2) != std::string::npos || out->count(name) != 0) {
      *error = std::string(kPinnedDigests) + ":" + std::to_string(n) + ": not NAME 0x<16 hex digits>, once: " + line;
      return false;
    }
    (*out)[name] = std::stoull(value.substr(2), nullptr, 16);
  }
  return true;
}

std::uint64_t digest_sincos() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kAnglePoints; ++i) {
    const SinCos sc = sincos_q30(grid::angle_point(i));
    d.add(sc.sin);
    d.add(sc.cos);
  }
  return d.h;
}

std::uint64_t digest_atan2() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kVectorPoints; ++i) {
    const grid::Vector v = grid::vector_point(i);
    Angle a{0};
    d.add(static_cast<std::uint32_t>(atan2_angle(v.y, v.x, &a)));
    d.add(a.bam);
  }
  return d.h;
}

std::uint64_t digest_isqrt() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kSqrtPoints; i += 3) d.add(isqrt32(grid::sqrt_point(i)));
  return d.h;
}

std::uint64_t digest_isqrt64() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kSqrt64Points; ++i) d.add(isqrt64(grid::sqrt64_point(i)));
  return d.h;
}

std::uint64_t digest_exp() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kExpPoints; ++i) d.add(exp_neg_q30(grid::exp_point(i)));
  return d.h;
}

std::uint64_t digest_division() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kDivPoints; ++i) {
    const grid::RoundedDivision r = grid::rounded_division_point(i);
    std::int32_t v = 0;
    d.add(static_cast<std::uint32_t>(div_round(r.num, r.den, r.frac_bits, &v)));
    d.add(v);
  }
  return d.h;
}

std::uint64_t digest_tables() {
  Digest d;
  for (int m = 0; m < kHoughAngles; ++m) {
    d.add(static_cast<std::int32_t>(kHoughTrig.cos[m]));
    d.add(static_cast<std::int32_t>(kHoughTrig.sin[m]));
  }
  return d.h;
}

// Every stride-th corpus frame with the core's camera model and the
// transform of its reading; false when the corpus cannot be read.
template <typename Visit>
bool for_corpus_frames(std::size_t stride, Visit visit) {
  std::vector<std::string> names;
  std::string error;
  if (!testing::corpus_names(testing::kCorpusDir, &names, &error)) return false;
  auto file = std::make_unique<testing::CorpusFile>();
  for (std::size_t i = 0; i < names.size(); i += stride) {
    if (!testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) return false;
    CameraModel model{};
    CameraTransform t{};
    (void)make_camera_model(kErs1100Camera, file->kind, &model);
    (void)camera_transform(kErs1100, host::head_angles(file->reading), host::leg_heights(file->reading), &t);
    visit(*file, model, t);
  }
  return true;
}

// The wall/line step over a fixed frame set: every 50th frame of the
// rendered corpus (55 frames of every scenario), with the frames' own bytes
// digested first so that a changed corpus is told apart from a changed core.
struct LineDigests {
  std::uint64_t frames, lines;
};

LineDigests digest_line_frames() {
  Digest frames, lines;
  auto w = std::make_unique<LineWorkspace>();
  const bool read = for_corpus_frames(50, [&](const testing::CorpusFile& file, const CameraModel& model,
                                              const CameraTransform& t) {
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) {
        frames.add(static_cast<std::uint32_t>(file.frame.y[y][x] | file.frame.c[y][x] << 8));
      }
    }
    LineResult r{};
    lines.add(static_cast<std::uint32_t>(extract_lines(file.frame, t, model, kDefaultLineParams, w.get(), &r)));
    const EdgePoints& p = w->points;
    lines.add(p.count);
    for (int k = 0; k < p.count; ++k) {
      lines.add(p.points[k].x);
      lines.add(p.points[k].y);
      lines.add(static_cast<std::uint32_t>(p.points[k].polarity) | static_cast<std::uint32_t>(p.points[k].axis) << 8);
    }
    for (const HoughAccumulator& acc : w->hough.acc) {
      for (const auto& row : acc.cells) {
        for (const HoughCount cell : row) lines.add(static_cast<std::uint32_t>(cell));
      }
    }
    lines.add(r.count);
    for (int k = 0; k < r.count; ++k) {
      const LineSegment& s = r.segments[k];
      const LineObservation& o = r.observations[k];
      for (const std::int32_t v : {s.m, s.rho, s.votes, s.reliability, s.x0, s.y0, s.x1, s.y1,
                                   static_cast<std::int32_t>(s.kind), o.end[0].x, o.end[0].y, o.end[1].x,
                                   o.end[1].y, o.lambda}) {
        lines.add(v);
      }
      lines.add(o.zeta.bam);
      lines.add(static_cast<std::uint32_t>(o.status));
      lines.add(static_cast<std::uint32_t>(s.band[0] | s.band[1] << 8 | s.band[2] << 16));
    }
    lines.add(static_cast<std::uint32_t>(r.painted.paired));
    lines.add(r.painted.lambda);
    lines.add(r.painted.zeta.bam);
  });
  return read ? LineDigests{frames.h, lines.h} : LineDigests{0, 0};
}

std::uint64_t digest_lines() { return digest_line_frames().lines; }

// The robot step over the same frames: the filtered planes, the robots, every
// search and both foot rules' observations.
std::uint64_t digest_robots() {
  Digest d;
  auto w = std::make_unique<RobotWorkspace>();
  auto r = std::make_unique<RobotResult>();
  const bool read = for_corpus_frames(50, [&](const testing::CorpusFile& file, const CameraModel& model,
                                              const CameraTransform& t) {
    for (const FootRule rule : {FootRule::pixel, FootRule::edge}) {
      d.add(static_cast<std::uint32_t>(extract_robots(file.frame, t, model, rule, w.get(), r.get())));
      d.add(r->count);
      d.add(static_cast<std::uint32_t>(r->tilt));
      for (int k = 0; k < r->count; ++k) {
        const StickerBlob& b = r->blobs[k];
        const FootSearch& f = r->searches[k];
        const RobotObservation& o = r->observations[k];
        for (const std::int32_t v : {static_cast<std::int32_t>(b.team), b.pixels, b.centre_x, b.centre_y, f.phi_step,
                                     f.chosen, f.foot_x, f.foot_y, static_cast<std::int32_t>(f.carpet_distance),
                                     static_cast<std::int32_t>(o.status), o.position.x, o.position.y, o.distance}) {
          d.add(v);
        }
        for (int u = 0; u < kFootSearches; ++u) {
          d.add(f.start_x[u]);
          d.add(static_cast<std::int32_t>(f.result[u]) | f.distance[u] << 8);
        }
      }
    }
    for (const auto& row : w->planes.c) {
      for (const std::uint8_t c : row) d.add(static_cast<std::uint32_t>(c));
    }
  });
  return read ? d.h : 0;
}

// The landmark step on every 10th corpus frame: blobs, pairs, axes, readings.
std::uint64_t digest_landmarks() {
  Digest d;
  auto w = std::make_unique<ColourWorkspace>();
  auto r = std::make_unique<LandmarkResult>();
  const bool read = for_corpus_frames(10, [&](const testing::CorpusFile& file, const CameraModel& model,
                                              const CameraTransform& t) {
    d.add(static_cast<std::uint32_t>(extract_landmarks(file.frame, t, model, w.get(), r.get())));
    d.add(r->blobs.count);
    d.add(r->blobs.runs_dropped);
    for (int k = 0; k < r->blobs.count; ++k) {
      const ColourBlob& b = r->blobs.blobs[k];
      for (const std::int32_t v : {static_cast<std::int32_t>(b.colour), b.pixels, b.x_min, b.y_max, b.sum_x, b.sum_yy,
                                   b.sum_xy}) {
        d.add(v);
      }
    }
    d.add(static_cast<std::uint32_t>(r->sightings.tilt));
    for (int k = 0; k < r->sightings.count; ++k) {
      const LandmarkSighting& s = r->sightings.sightings[k];
      for (const std::int32_t v : {s.landmark, s.top_x, s.top_y, s.bottom_x, s.bottom_y,
                                   static_cast<std::int32_t>(s.status), s.reading.distance}) {
        d.add(v);
      }
      d.add(s.reading.bearing.bam);
    }
  });
  return read ? d.h : 0;
}

// Sensor Resetting Localization over a fixed run: a Gaussian start, 20
// srl_step calls with fixed odometry and fixed readings of every kind (a
// wall, a painted line, an unknown line, a landmark; some of them no pose
// could have made, so that the resets draw samples), every particle and the
// estimate digested after each step. Integers only: no libm in the inputs.
std::uint64_t digest_srl() {
  Digest d;
  auto f = std::make_unique<ParticleFilter>();
  auto w = std::make_unique<FilterWorkspace>();
  const Pose start{-600 * kMmOne, 200 * kMmOne, angle_from_deg(30)};
  d.add(static_cast<std::uint32_t>(init_gaussian(2024, kDefaultFilterParams, start, 100 * kMmOne, 10 * kQ16One, f.get())));
  for (std::int32_t step = 0; step < 20; ++step) {
    const Odometry o{(step % 3 - 1) * 5 * kMmOne, 80 * kMmOne, angle_from_deg(step % 2 == 0 ? 5 : -3)};
    StepReadings r{};
    const LineKind kind = step % 3 == 0 ? LineKind::wall : step % 3 == 1 ? LineKind::line : LineKind::unknown;
    r.lines[r.line_count++] = LineReading{kind, (300 + 25 * step) * kMmOne, angle_from_deg(-60 + 7 * step)};
    if (step % 4 == 1) r.lines[r.line_count++] = LineReading{LineKind::wall, 700 * kMmOne + step, angle_from_deg(80)};
    if (step % 2 == 0) {
      r.landmarks[r.landmark_count++] =
          LandmarkReading{step % kLandmarkCount, (900 + 40 * step) * kMmOne, angle_from_deg(20 - 4 * step)};
    }
    StepResult out{};
    d.add(static_cast<std::uint32_t>(srl_step(o, r, f.get(), w.get(), &out)));
    for (const Particle& p : f->particles) {
      d.add(p.pose.x);
      d.add(p.pose.y);
      d.add(p.pose.theta.bam);
      d.add(p.weight);
    }
    const PoseEstimate& e = out.estimate;
    for (const std::int32_t v : {e.mean.x, e.mean.y, static_cast<std::int32_t>(e.mean.theta.bam), e.sd_x, e.sd_y,
                                 e.sd_theta_deg_q16, out.replaced, out.rejected, f->resets}) {
      d.add(v);
    }
  }
  for (const std::uint32_t s : f->rng.s) d.add(s);
  return d.h;
}

// One call a frame over the same frames, one filter carried through them
// (fixed odometry, a landmark every third frame): every result and the
// particles at the end.
std::uint64_t digest_process_frame() {
  std::vector<std::string> names;
  std::string error;
  if (!testing::corpus_names(testing::kCorpusDir, &names, &error)) return 0;
  Digest d;
  auto filter = std::make_unique<ParticleFilter>();
  auto w = std::make_unique<FrameWorkspace>();
  auto r = std::make_unique<FrameResult>();
  auto file = std::make_unique<testing::CorpusFile>();
  if (init_uniform(11, kDefaultFilterParams, filter.get()) != Status::ok) return 0;
  std::int32_t step = 0;
  for (std::size_t i = 0; i < names.size(); i += 50, ++step) {
    if (!testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) return 0;
    FrameSettings settings{};
    (void)make_frame_settings(file->kind, &settings);
    FrameInput in{};
    in.head = host::head_angles(file->reading);
    in.legs = host::leg_heights(file->reading);
    in.odometry = Odometry{0, 60 * kMmOne, angle_from_deg(step % 2 == 0 ? 5 : -5)};
    if (step % 3 == 0) in.landmarks[in.landmark_count++] = LandmarkReading{step % kLandmarkCount, 800 * kMmOne, angle_from_deg(-20)};
    d.add(static_cast<std::uint32_t>(process_frame(file->frame, in, settings, filter.get(), w.get(), r.get())));
    d.add(static_cast<std::uint32_t>(r->camera));
    d.add(r->lines.count);
    d.add(r->robots.count);
    for (int k = 0; k < r->robots.count; ++k) {
      d.add(r->robots.observations[k].position.x);
      d.add(r->robots.observations[k].position.y);
    }
    d.add(r->readings.line_count);
    for (int k = 0; k < r->readings.line_count; ++k) {
      d.add(static_cast<std::uint32_t>(r->readings.lines[k].kind));
      d.add(r->readings.lines[k].lambda);
      d.add(r->readings.lines[k].zeta.bam);
    }
    const PoseEstimate& e = r->step.estimate;
    for (const std::int32_t v : {e.mean.x, e.mean.y, static_cast<std::int32_t>(e.mean.theta.bam), e.sd_x, e.sd_y,
                                 e.sd_theta_deg_q16, r->step.replaced, r->step.rejected}) {
      d.add(v);
    }
  }
  for (const Particle& p : filter->particles) {
    d.add(p.pose.x);
    d.add(p.pose.y);
    d.add(p.pose.theta.bam);
    d.add(p.weight);
  }
  return d.h;
}

const Golden kGolden[] = {
    {"sincos_q30", digest_sincos},
    {"atan2_angle", digest_atan2},
    {"isqrt32", digest_isqrt},
    {"isqrt64", digest_isqrt64},
    {"exp_neg_q30", digest_exp},
    {"div_round", digest_division},
    {"kHoughTrig", digest_tables},
    {"extract_lines", digest_lines},
    {"extract_robots", digest_robots},
    {"extract_landmarks", digest_landmarks},
    {"srl", digest_srl},
    {"process_frame", digest_process_frame},
};

// The names the file holds beside kGolden's: the corpus, and the target
// program's (tests/target/run compares those).
constexpr const char* kCorpusDigest = "corpus_line_frames";
bool checked_elsewhere(const std::string& name) { return name.compare(0, 8, "firmware") == 0; }

TEST(Golden, CoreOutputsAreTheSameBitsOnEveryIsa) {
  std::map<std::string, std::uint64_t> pinned;
  std::string error;
  ASSERT_TRUE(read_pinned(&pinned, &error)) << error;
  ASSERT_EQ(pinned.count(kCorpusDigest), 1u) << kPinnedDigests << " has no " << kCorpusDigest;
  ASSERT_EQ(digest_line_frames().frames, pinned[kCorpusDigest])
      << "the corpus (build/corpus) is not the one the golden digest was made from: re-render it, or update the digests";
  for (const Golden& g : kGolden) {
    ASSERT_EQ(pinned.count(g.name), 1u) << kPinnedDigests << " has no " << g.name;
    EXPECT_EQ(g.compute(), pinned[g.name]) << g.name;
  }
  // Every pinned name is checked by something: no stale entry.
  for (const auto& p : pinned) {
    bool known = p.first == kCorpusDigest || checked_elsewhere(p.first);
    for (const Golden& g : kGolden) known = known || p.first == g.name;
    EXPECT_TRUE(known) << kPinnedDigests << ": " << p.first << " is checked by nothing";
  }
}

TEST(Golden, DISABLED_PrintDigests) {
  std::printf("%s 0x%016llx\n", kCorpusDigest, static_cast<unsigned long long>(digest_line_frames().frames));
  for (const Golden& g : kGolden) {
    std::printf("%s 0x%016llx\n", g.name, static_cast<unsigned long long>(g.compute()));
  }
}

}  // namespace
}  // namespace turf
