// The robot step against its double reference, stage by stage, on the
// rendered corpus (build/corpus; every frame on the host, every 10th under
// qemu): each stage of the reference gets the core's previous stage's
// output. Filtered planes, blobs and centres, start points, searches, foot
// pixels and flags bit for bit; field positions within 0.5 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "reference/robots.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace {

struct Tally {
  long frames = 0, robots = 0, searches = 0, found = 0, ground = 0;
  double worst_mm = 0;
  std::string worst_at;
};

// What the core and the reference make of one frame's camera reading.
struct Cameras {
  CameraModel model{};
  CameraTransform transform{};
  ref::Transform ref_transform{};
};

// The filtered planes, pixel by pixel.
void compare_planes(const testing::CorpusFile& file, RobotPlanes* planes) {
  ASSERT_EQ(median_filter(file.frame, planes), Status::ok);
  const ref::Planes ref_planes = ref::median_filter(file.frame);
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      ASSERT_EQ(planes->c[y][x], ref_planes[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)])
          << file.name << " pixel " << x << "," << y;
    }
  }
}

// Both foot rules' field positions from one search.
void compare_feet(const testing::CorpusFile& file, const FootSearch& f, const ref::SearchD& s, const Cameras& c,
                  Tally* tally) {
  const std::string& at = file.name;
  for (const FootRule rule : {FootRule::pixel, FootRule::edge}) {
    RobotObservation o{};
    const Status so = observe_foot(f, rule, c.transform, c.model, &o);
    const ref::FootObservationD ro = ref::observe_foot(s, rule, c.ref_transform, kErs1100Camera, file.kind);
    ASSERT_EQ(so, ro.status) << at;
    if (so != Status::ok) continue;
    ++tally->ground;
    const double d = std::hypot(o.position.x / 16.0 - ro.x_mm, o.position.y / 16.0 - ro.y_mm);
    ASSERT_NEAR(o.distance / 16.0, ro.distance_mm, 0.5) << at;
    if (d > tally->worst_mm) {
      tally->worst_mm = d;
      tally->worst_at = at;
    }
  }
}

// One blob's foot search (the core's phi, exactly in degrees: 2^32 units a
// turn) and what each foot rule makes of it.
void compare_search(const testing::CorpusFile& file, const RobotPlanes& planes, const ref::Planes& same_planes,
                    const StickerBlob& b, Angle phi, const Cameras& c, Tally* tally) {
  const std::string& at = file.name;
  FootSearch f{};
  ASSERT_EQ(search_foot(file.frame, planes, b, phi, &f), Status::ok);
  const double phi_deg = phi.signed_bam() * (360.0 / 4294967296.0);
  const ref::SearchD s = ref::search_foot(file.frame, same_planes, b.centre_x / 256.0, b.centre_y / 256.0, phi_deg);
  ASSERT_TRUE(f.phi_step == s.phi_step && f.step_x == s.step_x * 16384 && f.step_y == s.step_y * 16384) << at;
  for (int u = 0; u < kFootSearches; ++u) {
    ASSERT_TRUE(f.start_x[u] == s.start_x[u] * 16384 && f.start_y[u] == s.start_y[u] * 16384 &&
                f.result[u] == s.result[u])
        << at << " search " << u;
    if (f.result[u] == SearchResult::outside) continue;
    ASSERT_TRUE(f.pixel_x[u] == s.pixel_x[u] && f.pixel_y[u] == s.pixel_y[u] && f.distance[u] == s.distance[u])
        << at << " search " << u;
    ++tally->searches;
  }
  ASSERT_TRUE(f.found == s.found && f.chosen == s.chosen && f.foot_x == s.foot_x && f.foot_y == s.foot_y &&
              f.carpet_distance == s.carpet_distance)
      << at;
  tally->found += f.found;
  ASSERT_NO_FATAL_FAILURE(compare_feet(file, f, s, c, tally));
}

// One frame through every stage of both.
void compare_frame(const testing::CorpusFile& file, RobotPlanes* planes, StickerWorkspace* stickers, Tally* tally) {
  const std::string& at = file.name;
  ASSERT_NO_FATAL_FAILURE(compare_planes(file, planes));
  StickerBlobs blobs{};
  ASSERT_EQ(find_stickers(*planes, stickers, &blobs), Status::ok);
  ASSERT_EQ(blobs.runs_dropped, 0) << at;
  const ref::Planes same_planes = ref::from_core(*planes);
  const std::vector<ref::BlobD> ref_blobs = ref::find_stickers(same_planes);
  ASSERT_EQ(blobs.count, static_cast<int>(ref_blobs.size())) << at;
  Cameras c;
  const HeadAngles head = host::head_angles(file.reading);
  const LegHeights legs = host::leg_heights(file.reading);
  ASSERT_EQ(make_camera_model(kErs1100Camera, file.kind, &c.model), Status::ok);
  ASSERT_EQ(camera_transform(kErs1100, head, legs, &c.transform), Status::ok);
  ASSERT_EQ(ref::camera_transform(kErs1100, head, legs, &c.ref_transform), Status::ok);
  Angle phi{0};
  const Status tilt = image_tilt(c.transform, &phi);
  for (int k = 0; k < blobs.count; ++k) {
    const StickerBlob& b = blobs.blobs[k];
    const ref::BlobD& r = ref_blobs[static_cast<std::size_t>(k)];
    ASSERT_TRUE(b.team == r.team && b.pixels == r.pixels && b.x_min == r.x_min && b.x_max == r.x_max &&
                b.y_min == r.y_min && b.y_max == r.y_max && b.centre_x == r.centre_x * 256 &&
                b.centre_y == r.centre_y * 256)
        << at << " blob " << k << ": core " << b.pixels << " px, centre " << b.centre_x / 256.0 << ","
        << b.centre_y / 256.0 << "; reference " << r.pixels << " px, " << r.centre_x << "," << r.centre_y;
    ++tally->robots;
    if (tilt != Status::ok) continue;
    ASSERT_NO_FATAL_FAILURE(compare_search(file, *planes, same_planes, b, phi, c, tally));
  }
  ++tally->frames;
}

TEST(RobotsDifferential, CoreMatchesTheReferenceStageByStage) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(testing::kCorpusDir, &names, &error)) << error;
  auto file = std::make_unique<testing::CorpusFile>();
  auto planes = std::make_unique<RobotPlanes>();
  auto stickers = std::make_unique<StickerWorkspace>();
  Tally t;
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) << error;
    ASSERT_NO_FATAL_FAILURE(compare_frame(*file, planes.get(), stickers.get(), &t));
  }
  std::printf("  %ld frames: filtered planes equal; %ld robots, %ld searches equal (%ld feet found);\n"
              "    %ld field positions (both foot rules), worst |fixed - reference| %.4f mm (%s)\n",
              t.frames, t.robots, t.searches, t.found, t.ground, t.worst_mm, t.worst_at.c_str());
  EXPECT_GT(t.robots * testing::corpus_stride(), 500);  // the corpus has 638
  EXPECT_LE(t.worst_mm, 0.5);
}

}  // namespace
}  // namespace turf
