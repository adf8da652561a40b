// One frame's walls/lines, robots and landmarks, from the core or from the
// double reference, in one form for `turf lines`, `turf robots` and `turf
// landmarks` (JSON, pictures) and their differential checks (host only).
#ifndef TURF_EVAL_FRAME_REPORTS_HPP
#define TURF_EVAL_FRAME_REPORTS_HPP

#include <vector>

#include "eval/frame_input.hpp"
#include "host/json.hpp"
#include "turf/landmarks.hpp"
#include "turf/lines.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace eval {

using host::Json;

enum class Implementation : std::uint8_t { core, reference };

struct EdgePointReport {
  double x, y;  // px
  Polarity polarity;
};

struct SegmentReport {
  Polarity polarity;
  int m, rho, votes, reliability;
  LineKind kind;
  double end_px[4];
  Status status;  // the observation's
  bool clipped[2];
  double end_mm[4], lambda_mm, zeta_deg;
  bool field_toward_robot;
  int field_pixels[2];  // KindRule::thesis's counts
  int band[3];          // KindRule::band's samples: narrow, open, other
};

struct LinesReport {
  KindRule kind_rule = KindRule::band;
  HoughRule hough = HoughRule::windowed;
  int edge_points = 0, edge_points_dropped = 0;
  std::vector<EdgePointReport> points;
  std::vector<SegmentReport> segments;
  bool paired = false;  // a painted line's two edges: one reading at its centre
  double painted_lambda_mm = 0, painted_zeta_deg = 0;
};

// Failures: the wall/line step's status.
bool report_lines(const FrameWithCamera& input, const LineParams& params, Implementation impl, LinesReport* out,
                  Failure* f);
// docs/lines.md ("Command line"): {"status","kind_rule","hough","edge_points","edge_points_dropped","segments",
// "painted"[,"points"]}.
Json lines_json(const LinesReport& r, bool with_points);

struct RobotReport {
  Team team;
  int pixels;
  double centre_x, centre_y;
  bool searched;  // a foot search was made (phi defined)
  double start[kFootSearches][2];
  SearchResult result[kFootSearches];
  int pixel[kFootSearches][2];
  int foot_x, foot_y;
  bool found;
  Status status;  // the observation's
  double x_mm, y_mm, distance_mm;
};

struct RobotsReport {
  Status tilt = Status::ok;
  int runs_dropped = 0;  // sticker runs beyond kMaxStickerRuns (a team with more gives no robot)
  std::vector<RobotReport> robots;
};

// Failures: the robot step's status.
bool report_robots(const FrameWithCamera& input, FootRule rule, Implementation impl, RobotsReport* out, Failure* f);
// docs/robots.md ("Command line"): {"status","tilt","robots"}.
Json robots_json(const RobotsReport& r);

struct BlobReport {
  CdtBit colour;
  int pixels, x_min, y_min, x_max, y_max;
};

struct LandmarkReport {
  int landmark, top_blob, bottom_blob, pixels;  // landmark: index into kLandmarks; blobs into LandmarksReport::blobs
  double top[2], bottom[2], centre[2];          // the axis's points T, B, M (px)
  bool clipped;
  Status status;                     // ok: usable
  double distance_mm, bearing_deg;  // when usable (bearing counter-clockwise from forward)
};

struct LandmarksReport {
  Status tilt = Status::ok;
  std::vector<BlobReport> blobs;
  std::vector<LandmarkReport> landmarks;
};

// The reference measures by the height rule (the core's). Failures: the landmark step's status.
bool report_landmarks(const FrameWithCamera& input, Implementation impl, LandmarksReport* out, Failure* f);
// docs/landmarks.md ("Command line"): {"status","tilt","landmarks"}.
Json landmarks_json(const LandmarksReport& r);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_FRAME_REPORTS_HPP
