// Fuzz target: the robot step (robots.hpp) on an arbitrary frame and camera
// state: extract_robots, against its double reference stage by stage
// (src/reference/robots: median filter, stickers, foot search, foot on the
// field), each reference stage fed what the core's stage got.
// Properties: a foot rule with no name gives invalid_argument and an
// untouched result; otherwise ok, with counts within their caps (red ones
// first, at most kMaxRobotsPerTeam a team), statuses from the documented
// set, a search only where the image tilt is ok; the filtered planes, the
// blobs (none of a team with more than kMaxStickerRuns runs), searches and
// foot decisions equal the reference's, and every field position is within 0.5 mm of it
// plus ground_point_far_error_mm (the error that grows with the distance).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "reference/robots.hpp"
#include "turf/robots.hpp"

namespace {
turf::Frame g_frame;
turf::RobotWorkspace g_workspace;
turf::RobotResult g_result, g_sentinel;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  using fuzz::is_one_of;
  fuzz::Input in(data, size);
  const fuzz::CameraState camera = fuzz::camera_state(&in);
  const std::uint8_t rule_byte = in.u8();
  const FootRule rule = rule_byte >= 250 ? static_cast<FootRule>(rule_byte) : rule_byte % 2 ? FootRule::pixel : FootRule::edge;
  in.bytes(&g_frame, sizeof g_frame);
  fuzz::Cameras cams{};
  if (!fuzz::cameras_of(camera, &cams)) return 0;
  const CameraModel& model = cams.model;
  const CameraTransform& t = cams.transform;
  const ref::Transform& exact = cams.exact;
  std::memset(&g_result, 0x6B, sizeof g_result);
  std::memset(&g_sentinel, 0x6B, sizeof g_sentinel);
  const Status s = extract_robots(g_frame, t, model, rule, &g_workspace, &g_result);
  if (rule != FootRule::pixel && rule != FootRule::edge) {
    FUZZ_CHECK(s == Status::invalid_argument);
    FUZZ_CHECK(std::memcmp(&g_result, &g_sentinel, sizeof g_result) == 0);
    return 0;
  }
  FUZZ_CHECK(s == Status::ok);
  const RobotResult& r = g_result;
  FUZZ_CHECK(r.count >= 0 && r.count <= kMaxRobots && r.runs_dropped >= 0);
  FUZZ_CHECK(is_one_of(r.tilt, {Status::ok, Status::looking_backwards, Status::camera_vertical}));
  int per_team[kTeams] = {0, 0};
  for (int k = 0; k < r.count; ++k) {
    const StickerBlob& b = r.blobs[k];
    FUZZ_CHECK(b.team == Team::red || b.team == Team::blue);
    FUZZ_CHECK(k == 0 || static_cast<int>(r.blobs[k - 1].team) <= static_cast<int>(b.team));
    FUZZ_CHECK(++per_team[static_cast<int>(b.team)] <= kMaxRobotsPerTeam);
    FUZZ_CHECK(b.pixels > 0 && b.x_min >= 0 && b.x_max < kImageWidth && b.y_min >= 0 && b.y_max < kImageHeight &&
               b.x_min <= b.x_max && b.y_min <= b.y_max);
    if (r.tilt == Status::ok) {
      FUZZ_CHECK(is_one_of(r.observations[k].status, {Status::ok, Status::outside_image, Status::camera_below_ground,
                                                       Status::ray_parallel, Status::behind_camera, Status::overflow}));
    }
  }

  // The reference, stage by stage.
  const ref::Planes planes = ref::median_filter(g_frame);
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      FUZZ_CHECK(g_workspace.planes.c[y][x] == planes[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]);
    }
  }
  const std::vector<ref::BlobD> blobs = ref::find_stickers(ref::from_core(g_workspace.planes));
  FUZZ_CHECK(static_cast<int>(blobs.size()) == r.count);
  Angle phi{0};
  FUZZ_CHECK(image_tilt(t, &phi) == r.tilt);
  const double phi_deg = phi.signed_bam() * (360.0 / 4294967296.0);
  for (int k = 0; k < r.count; ++k) {
    const StickerBlob& b = r.blobs[k];
    const ref::BlobD& q = blobs[static_cast<std::size_t>(k)];
    FUZZ_CHECK(b.team == q.team && b.pixels == q.pixels && b.x_min == q.x_min && b.x_max == q.x_max &&
               b.y_min == q.y_min && b.y_max == q.y_max && b.centre_x == q.centre_x * 256 &&
               b.centre_y == q.centre_y * 256);
    if (r.tilt != Status::ok) continue;
    const FootSearch& f = r.searches[k];
    const ref::SearchD sd = ref::search_foot(g_frame, ref::from_core(g_workspace.planes), b.centre_x / 256.0,
                                             b.centre_y / 256.0, phi_deg);
    FUZZ_CHECK(f.phi_step == sd.phi_step && f.found == sd.found && f.chosen == sd.chosen && f.foot_x == sd.foot_x &&
               f.foot_y == sd.foot_y && f.carpet_distance == sd.carpet_distance);
    const RobotObservation& o = r.observations[k];
    const ref::FootObservationD ro = ref::observe_foot(sd, rule, exact, kErs1100Camera, camera.kind);
    FUZZ_CHECK(o.status == ro.status);
    if (o.status == Status::ok) {
      FUZZ_CHECK(std::hypot(o.position.x / 16.0 - ro.x_mm, o.position.y / 16.0 - ro.y_mm) <=
                 0.5 + ref::ground_point_far_error_mm(ro.distance_mm, exact.t[2][3]));
    }
  }
  return 0;
}
