// turf: other robots from one frame (thesis sec. 2.4): the pixel where a
// robot stands on the carpet, and that point on the field.
//
//   frame --median_filter--> RobotPlanes (red, dark blue, dark green, 3x3 median)
//         --find_stickers--> StickerBlobs (at most two a team, with centres)
//         --search_foot (image tilt phi)--> FootSearch (41 searches, the foot pixel)
//         --observe_foot (camera geometry)--> RobotObservation (x, y, distance)
//
// extract_robots runs them all. Every stage is a function over the plain
// fixed-size structs below, with a workspace the caller owns where it needs
// scratch (place it in static storage). Nothing allocates or keeps state.
// Definitions, rules and the reasons for them: docs/robots.md.
#ifndef TURF_ROBOTS_HPP
#define TURF_ROBOTS_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/fixed.hpp"
#include "turf/frame.hpp"
#include "turf/status.hpp"

namespace turf {

// ------------------------------------------------------------------ median filter

// The C-image bits the robot step reads (thesis sec. 2.4.2): the team
// stickers, red and dark blue, and the carpet, dark green.
constexpr std::uint8_t kRobotPlanesMask = kCdtRed | kCdtDarkBlue | kCdtDarkGreen;

// The three planes after the 3x3 binary median: a bit is set when 5 or more
// of the 9 pixels around it (itself included) have it; outside the image the
// frame's border pixels are repeated. Other bits are 0.
struct alignas(4) RobotPlanes {
  std::uint8_t c[kImageHeight][kImageWidth];
};

// Statuses: invalid_argument (a null pointer).
Status median_filter(const Frame& frame, RobotPlanes* out) noexcept;

// ------------------------------------------------------------------ stickers

enum class Team : std::uint8_t { red, blue };
constexpr int kTeams = 2;

// At most this many robots of one team are measured in one frame (the
// thesis measured up to two in view); the largest blobs win.
constexpr int kMaxRobotsPerTeam = 2;
// Sticker pixels closer than this (Chebyshev distance, pixels) belong to one
// robot: the patches on its sides and top are apart by the body's edges.
constexpr int kStickerGapPx = 5;
// A blob of fewer pixels is noise, not a robot.
constexpr int kMinStickerPixels = 4;
// Runs of sticker pixels a team may have in one frame (scratch capacity).
// A team with more gives no blob: its first kMaxStickerRuns runs, in raster
// order, would be the image's top only; a field scene has at most 85 (the
// corpus), a frame of noise 630 or more (docs/robots.md, "Too many runs").
constexpr int kMaxStickerRuns = 256;

// One robot's stickers: the centre by the thesis's rule (sec. 2.4.3): the
// vertical line that splits its pixels into equal halves left and right
// and the horizontal one that splits them top and bottom.
struct StickerBlob {
  Team team;
  std::int32_t pixels;
  std::int32_t x_min, y_min, x_max, y_max;  // bounding box, pixels
  subpx_q8 centre_x, centre_y;              // on the half-pixel grid
};

struct StickerBlobs {
  std::int32_t count;          // blobs[0 .. count): red ones first, then blue, each largest first
  std::int32_t runs_dropped;   // sticker runs beyond kMaxStickerRuns, both teams (that team gave no blob)
  StickerBlob blobs[kTeams * kMaxRobotsPerTeam];
};

// Scratch of find_stickers: each team's runs and their grouping.
struct StickerWorkspace {
  struct Run {
    std::uint8_t y, x0, x1;  // row y, pixels x0 .. x1
    std::uint16_t parent;    // union-find
  };
  Run runs[kTeams][kMaxStickerRuns];
  std::int32_t pixels[kTeams][kMaxStickerRuns];
  // The chosen blob's pixels per column and per row; the columns first as
  // differences (+1 where a run starts, -1 after it ends), hence one more.
  std::int16_t column[kImageWidth + 1];
  std::int16_t row[kImageHeight];
};

// Statuses: invalid_argument (null pointers).
Status find_stickers(const RobotPlanes& planes, StickerWorkspace* workspace, StickerBlobs* out) noexcept;

// ------------------------------------------------------------------ foot search

// Thesis sec. 2.4.3: 41 start points u = -20 .. 20 on the field-parallel line
// through the centre, (u cos phi + c_x, u sin phi + c_y) (eq. 2.4.1), each
// searched along (-sin phi, cos phi) for dark green.
constexpr int kFootSearches = 41;
constexpr int kFootSearchHalfWidth = 20;
// Image points of the search in 1/16384 px (exact sums of the q14 direction).
using px_q14 = std::int32_t;
constexpr int kPxQ14Shift = 14;

enum class SearchResult : std::uint8_t {
  outside,  // the start point is not in the image: not searched
  found,    // dark green at `pixel`, `distance` steps from the start
  border,   // no dark green before the image's border; `pixel` the last one inside
};

struct FootSearch {
  // phi rounded to the Hough table's 2 deg (cos and sin from kHoughTrig).
  std::int32_t phi_step;       // phi ~ 2 phi_step deg, -90 .. 90
  px_q14 step_x, step_y;       // one step of the search: (-sin, cos) of 2 phi_step deg
  px_q14 start_x[kFootSearches], start_y[kFootSearches];
  SearchResult result[kFootSearches];
  std::uint8_t pixel_x[kFootSearches], pixel_y[kFootSearches];
  std::int16_t distance[kFootSearches];  // steps of 1 px along the search
  // The output: the farthest search that found dark green (ties: the
  // smallest u), or if none did, the border pixel farthest from the start
  // line (ties: the smallest u), flagged: the robot is nearer than that point.
  bool found;
  std::int32_t chosen;             // its index, u = chosen - 20
  std::int32_t foot_x, foot_y;     // pixel
  // For FootRule::edge: the chosen search's first sample, counting back from
  // the one it found, that the unfiltered C-image still calls dark green
  // (the median moves the carpet's edge next to thin things such as a leg
  // or a painted line); its distance, <= distance[chosen].
  std::int16_t carpet_distance;
};

// `frame` is the unfiltered frame of `planes` (for carpet_distance). The
// start point u = 0 is the centre, inside the image: every call searches.
// Statuses: invalid_argument (a null pointer, a centre outside the image).
Status search_foot(const Frame& frame, const RobotPlanes& planes, const StickerBlob& blob, Angle phi,
                   FootSearch* out) noexcept;

// ------------------------------------------------------------------ observation

// Which image point of a found foot goes to the field.
enum class FootRule : std::uint8_t {
  pixel,  // the thesis: the centre of the first dark-green pixel
  edge,   // where the carpet begins: half a step before the sample at carpet_distance
};
constexpr FootRule kDefaultFootRule = FootRule::edge;  // docs/accuracy.md ("Robots"): smaller bias at 500..1000 mm

struct RobotObservation {
  Status status;       // ok, or ground_point's reason the foot pixel has no field point
  GroundPoint position;  // Sigma_robot, mm_q4: x to the right, y forward
  mm_q4 distance;        // |position|
  bool found;            // false: the robot is nearer than `position`
};

// The foot through the camera geometry (sec. 3.5): by `rule` for a found
// foot, the border pixel's centre otherwise.
// Statuses (also in out->status): ok, invalid_argument (a null pointer, a
// rule with no name), and ground_point's.
Status observe_foot(const FootSearch& search, FootRule rule, const CameraTransform& transform,
                    const CameraModel& camera, RobotObservation* out) noexcept;

// ------------------------------------------------------------------ all of it

constexpr int kMaxRobots = kTeams * kMaxRobotsPerTeam;

struct RobotResult {
  std::int32_t count;  // robots[0 .. count), as StickerBlobs orders them
  StickerBlob blobs[kMaxRobots];
  FootSearch searches[kMaxRobots];
  RobotObservation observations[kMaxRobots];
  std::int32_t runs_dropped;
  Status tilt;  // image_tilt's status; not ok: no search was made
};

struct RobotWorkspace {
  RobotPlanes planes;
  StickerWorkspace stickers;
};

// The whole robot step of one frame. Statuses: invalid_argument (null
// pointers, a rule with no name). A robot whose foot could not be placed is
// not a failure: see its observation's status (and `tilt`).
Status extract_robots(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                      FootRule rule, RobotWorkspace* workspace, RobotResult* out) noexcept;

}  // namespace turf

#endif  // TURF_ROBOTS_HPP
