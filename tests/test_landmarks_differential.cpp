// The landmark step against its double reference, stage by stage, on the
// rendered corpus with noise and clean (build/corpus, build/corpus-clean;
// every frame on the host, every 10th under qemu) and on frames built by hand
// (speckle of every density, pillars in it, the run capacity overrun): each
// stage of the reference gets the core's previous stage's output. Blobs,
// capacities, pairs, names, flags, axis points and statuses bit for bit;
// distances and bearings within the bounds below.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "landmarks_fixtures.hpp"
#include "reference/landmarks.hpp"

namespace turf {
namespace {

// Blobs, pairs and the axis points are integers by docs/landmarks.md's rules
// (q8 centroids, phi on the 2 deg grid with kHoughTrig, every rounding said):
// equal bit for bit. The measurement is in double in the reference; its bounds,
// about 4x the worst measured on the host (x86-64) over both corpora and the
// frames built by hand (the test prints the worst of each):
// - distance: 5e-4 relative. Measured 1.1e-4 (0.14 mm at 1.5 m: the mm_q4
//   lens position, offsets and result; the core's pi R / 4 is 39.25 mm);
// - bearing: 0.01 deg. Measured 0.0030 deg.
constexpr double kDistanceBound = 5e-4, kBearingBoundDeg = 0.01;

struct Worst {
  double value = 0;
  std::string at;
  void see(double v, const std::string& where) {
    if (v > value) {
      value = v;
      at = where;
    }
  }
};

struct Tally {
  long frames = 0, blobs = 0, runs_dropped = 0, sightings = 0, measured = 0;
  Worst distance, distance_mm, bearing_deg;
};

// What the core and the reference make of one camera reading.
struct Cameras {
  CameraModel model{};
  CameraTransform transform{};
  ref::Transform ref_transform{};
  CameraKind kind = CameraKind::pinhole;
};

Cameras cameras_of(const HeadAngles& head, const LegHeights& legs, CameraKind kind) {
  Cameras c;
  c.kind = kind;
  EXPECT_EQ(make_camera_model(kErs1100Camera, kind, &c.model), Status::ok);
  EXPECT_EQ(camera_transform(kErs1100, head, legs, &c.transform), Status::ok);
  EXPECT_EQ(ref::camera_transform(kErs1100, head, legs, &c.ref_transform), Status::ok);
  return c;
}

double degrees(Angle a) { return a.signed_bam() * (360.0 / 4294967296.0); }
double wrapped(double deg) { return std::remainder(deg, 360.0); }

void compare_blobs(const std::string& at, const ColourBlobs& b, const ref::ColourBlobsD& r, Tally* t) {
  ASSERT_EQ(b.count, static_cast<int>(r.blobs.size())) << at;
  ASSERT_EQ(b.runs_dropped, r.runs_dropped) << at;
  ASSERT_EQ(b.blobs_dropped, r.blobs_dropped) << at;
  for (int k = 0; k < b.count; ++k) {
    const ColourBlob& c = b.blobs[k];
    const ref::ColourBlobD& d = r.blobs[static_cast<std::size_t>(k)];
    ASSERT_TRUE(c.colour == d.colour && c.pixels == d.pixels && c.x_min == d.x_min && c.y_min == d.y_min &&
                c.x_max == d.x_max && c.y_max == d.y_max && c.sum_x == d.sum_x && c.sum_y == d.sum_y &&
                c.sum_xx == d.sum_xx && c.sum_yy == d.sum_yy && c.sum_xy == d.sum_xy)
        << at << " blob " << k << ": core colour " << int{c.colour} << ", " << c.pixels << " px, box " << c.x_min
        << "," << c.y_min << "-" << c.x_max << "," << c.y_max << "; reference colour " << int{d.colour} << ", "
        << d.pixels << " px, box " << d.x_min << "," << d.y_min << "-" << d.x_max << "," << d.y_max;
  }
  t->blobs += b.count;
  t->runs_dropped += b.runs_dropped;
}

// One pair's decisions and axis points.
void compare_pair(const std::string& at, const LandmarkSighting& s, const ref::SightingD& r) {
  ASSERT_TRUE(s.landmark == r.landmark && s.top_blob == r.top_blob && s.bottom_blob == r.bottom_blob &&
              s.pixels == r.pixels && s.clipped == r.clipped && s.status == r.status)
      << at << ": core landmark " << s.landmark << " blobs " << s.top_blob << "/" << s.bottom_blob << " "
      << status_name(s.status) << (s.clipped ? " clipped" : "") << "; reference " << r.landmark << " blobs "
      << r.top_blob << "/" << r.bottom_blob << " " << status_name(r.status) << (r.clipped ? " clipped" : "");
  const subpx_q8 core[6] = {s.top_x, s.top_y, s.bottom_x, s.bottom_y, s.centre_x, s.centre_y};
  const double want[6] = {r.top_x, r.top_y, r.bottom_x, r.bottom_y, r.centre_x, r.centre_y};
  const char* names[6] = {"top_x", "top_y", "bottom_x", "bottom_y", "centre_x", "centre_y"};
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(core[i], want[i] * 256) << at << " " << names[i] << ": core " << core[i] / 256.0 << ", reference "
                                      << want[i];
  }
}

// The core's measurement of one pair against the reference's (of the same points).
void compare_reading(const std::string& at, const LandmarkSighting& pair, const ref::SightingD& ref_pair,
                     const Cameras& c, Tally* t) {
  LandmarkSighting s = pair;
  const Status st = measure_landmark(c.transform, c.model, &s);
  ASSERT_EQ(st, s.status) << at;
  ref::SightingD r = ref_pair;
  ref::measure_landmark(c.ref_transform, kErs1100Camera, c.kind, ref::LandmarkDistanceRule::height, &r);
  ASSERT_EQ(s.status, r.status) << at << ": core " << status_name(s.status) << ", reference " << status_name(r.status);
  if (s.status != Status::ok) return;
  ++t->measured;
  ASSERT_EQ(s.reading.landmark, s.landmark) << at;
  const double d = s.reading.distance / 16.0, b = degrees(s.reading.bearing);
  t->distance.see(std::fabs(d / r.distance_mm - 1), at);
  t->distance_mm.see(std::fabs(d - r.distance_mm), at + " at " + std::to_string(r.distance_mm) + " mm");
  t->bearing_deg.see(std::fabs(wrapped(b - r.bearing_deg)), at);
  ASSERT_NEAR(d / r.distance_mm, 1.0, kDistanceBound) << at << ": core " << d << " mm, reference " << r.distance_mm
                                                      << " mm";
  ASSERT_NEAR(wrapped(b - r.bearing_deg), 0.0, kBearingBoundDeg) << at << ": core " << b << " deg, reference "
                                                                 << r.bearing_deg << " deg";
}

// One frame through every stage of both, and the core's whole step against its stages.
void compare_frame(const std::string& at, const Frame& frame, const Cameras& c, ColourWorkspace* ws, Tally* t) {
  auto blobs = std::make_unique<ColourBlobs>();
  ASSERT_EQ(find_colour_blobs(frame, ws, blobs.get()), Status::ok);
  ASSERT_NO_FATAL_FAILURE(compare_blobs(at, *blobs, ref::find_colour_blobs(frame), t));
  ++t->frames;
  Angle phi{0};
  const Status tilt = image_tilt(c.transform, &phi);
  auto whole = std::make_unique<LandmarkResult>();
  ASSERT_EQ(extract_landmarks(frame, c.transform, c.model, ws, whole.get()), Status::ok);
  ASSERT_EQ(whole->sightings.tilt, tilt) << at;
  if (tilt != Status::ok) {
    ASSERT_EQ(whole->sightings.count, 0) << at;
    return;
  }
  auto pairs = std::make_unique<LandmarkSightings>();
  ASSERT_EQ(pair_landmarks(*blobs, phi, pairs.get()), Status::ok);
  const ref::SightingsD r = ref::pair_landmarks(ref::from_core(*blobs), degrees(phi));
  ASSERT_EQ(pairs->count, static_cast<int>(r.sightings.size())) << at;
  ASSERT_EQ(pairs->dropped, r.dropped) << at;
  ASSERT_EQ(whole->sightings.count, pairs->count) << at;
  for (int k = 0; k < pairs->count; ++k) {
    const std::string where = at + " sighting " + std::to_string(k);
    const ref::SightingD& rk = r.sightings[static_cast<std::size_t>(k)];
    ASSERT_NO_FATAL_FAILURE(compare_pair(where, pairs->sightings[k], rk));
    ASSERT_NO_FATAL_FAILURE(compare_reading(where, pairs->sightings[k], rk, c, t));
    ++t->sightings;
    LandmarkSighting one = pairs->sightings[k];
    measure_landmark(c.transform, c.model, &one);
    const LandmarkSighting& w = whole->sightings.sightings[k];
    ASSERT_TRUE(w.status == one.status && w.reading.distance == one.reading.distance &&
                w.reading.bearing == one.reading.bearing)
        << where << ": extract_landmarks differs from its stages";
  }
}

void print_tally(const char* what, const Tally& t) {
  std::printf("  %s: %ld frames, %ld blobs (%ld runs dropped) equal; %ld sightings' pairs, axis points and\n"
              "    statuses equal; %ld measured: worst distance %.2e relative (%s), %.4f mm (%s),\n"
              "    bearing %.5f deg (%s)\n",
              what, t.frames, t.blobs, t.runs_dropped, t.sightings, t.measured, t.distance.value,
              t.distance.at.c_str(), t.distance_mm.value, t.distance_mm.at.c_str(), t.bearing_deg.value,
              t.bearing_deg.at.c_str());
}

void compare_corpus(const char* dir, Tally* t) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(dir, &names, &error)) << error;
  auto file = std::make_unique<testing::CorpusFile>();
  auto ws = std::make_unique<ColourWorkspace>();
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(dir, names[i], file.get(), &error)) << error;
    const Cameras c = cameras_of(host::head_angles(file->reading), host::leg_heights(file->reading), file->kind);
    ASSERT_NO_FATAL_FAILURE(compare_frame(std::string(dir) + "/" + names[i], file->frame, c, ws.get(), t));
  }
}

TEST(LandmarksDifferential, CoreMatchesTheReferenceOnTheCorpus) {
  for (const char* dir : {testing::kCorpusDir, "build/corpus-clean"}) {
    Tally t;
    ASSERT_NO_FATAL_FAILURE(compare_corpus(dir, &t));
    print_tally(dir, t);
    EXPECT_GT(t.measured * testing::corpus_stride(), 300) << dir << ": the corpus shows pillars";
  }
}

TEST(LandmarksDifferential, CoreMatchesTheReferenceOnFramesBuiltByHand) {
  const LevelCamera level = level_camera();
  const Cameras c = cameras_of(level.head, level.legs, CameraKind::pinhole);
  // Rolled both ways: phi about -17 and 23 deg, off the grid, the vertical's sine of either sign.
  const Cameras rolled[2] = {cameras_of({Angle{0}, Angle{0}, angle_from_deg(17)}, level.legs, CameraKind::pinhole),
                             cameras_of({Angle{0}, Angle{0}, angle_from_deg(-23)}, level.legs, CameraKind::thesis)};
  auto ws = std::make_unique<ColourWorkspace>();
  Tally t;
  // Speckle from sparse (a few runs, small blobs) to dense (runs dropped, blobs dropped).
  for (const int percent : {2, 5, 10, 20, 35, 50, 70, 90}) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      auto f = speckled(seed * 7919u + static_cast<std::uint32_t>(percent), percent);
      const std::string at = "speckle " + std::to_string(percent) + "% seed " + std::to_string(seed);
      ASSERT_NO_FATAL_FAILURE(compare_frame(at, *f, c, ws.get(), &t));
      // Pillars of every kind, wide and narrow, in sparse speckle.
      if (percent > 5) continue;
      for (int k = 0; k < 7; ++k) {
        const int w = 3 + (k * 5 + static_cast<int>(seed)) % 8, rows = 3 + (k * 3 + static_cast<int>(seed)) % 9;
        const CdtBit other = kLandmarkColour[1 + k % 3];
        paint_pillar(f.get(), 1 + 12 * k, 1 + 12 * k + w, 4 + 2 * k + static_cast<int>(seed), rows,
                     k % 2 ? kCdtPink : other, k % 2 ? other : kCdtPink);
      }
      ASSERT_NO_FATAL_FAILURE(compare_frame(at + " with pillars", *f, c, ws.get(), &t));
      ASSERT_NO_FATAL_FAILURE(compare_frame(at + " with pillars, rolled", *f, rolled[seed % 2], ws.get(), &t));
    }
  }
  ASSERT_NO_FATAL_FAILURE(compare_frame("edge stacks", *edge_stacks(), c, ws.get(), &t));
  // Every even column pink, green too in every third row: 3520 runs.
  auto f = carpet();
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; x += 2) f->c[y][x] = kCdtPink | (y % 3 == 0 ? kCdtGreen : 0);
  }
  const long dropped_before = t.runs_dropped;
  ASSERT_NO_FATAL_FAILURE(compare_frame("even columns", *f, c, ws.get(), &t));
  EXPECT_EQ(t.runs_dropped - dropped_before, 44 * 60 + 44 * 20 - kMaxColourRuns);  // pink runs, green runs
  print_tally("frames built by hand", t);
  EXPECT_GT(t.measured, 20);
}

}  // namespace
}  // namespace turf
