// The synthetic camera (host only): renders a frame the way the ERS-1100's
// camera would see the world, with its ground truth. Rays come from the
// synthetic camera's own forward camera (sim/camera.hpp), written from the
// thesis's equations apart from the double reference, so that the reference
// that checks the frames (tests/test_synthetic_camera.cpp) is an independent
// oracle; the camera model (pinhole or the thesis's) is the one the library
// measures with.
#ifndef TURF_SIM_RENDER_HPP
#define TURF_SIM_RENDER_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/camera.hpp"
#include "host/camera_state.hpp"
#include "sim/world.hpp"
#include "turf/frame.hpp"

namespace turf {
namespace sim {

// A camera state in the core's formats (q16 degrees, 1/16 mm; rounded to
// nearest), and read back from them: what the core would see of it, in
// degrees (as the core's Angle holds them: [-180, 180)) and mm.
using host::head_angles;
using host::leg_heights;
CameraState core_resolution(const CameraState& s);

// The camera's imperfections, each a named knob (docs/synthetic_camera.md).
struct RenderSettings {
  double y_noise = 3.0;            // sd of the noise added to Y, levels
  double uv_noise = 2.0;           // sd of the noise added to U and V, levels
  double cdt_error_rate = 0.002;   // fraction of pixels whose C byte has one bit flipped
  double leg_error_sd_mm = 1.5;    // actual leg heights: the posture's + N(0, sd) ...
  double leg_error_max_mm = 3.0;   // ... clipped to +-max (the thesis: "2-3 mm")
  double head_noise_sd_deg = 0.1;  // head encoder noise: actual = reading + N(0, sd)
  CameraKind camera = CameraKind::pinhole;

  static RenderSettings thesis_conditions() { return RenderSettings{}; }
  static RenderSettings clean();  // no noise, no CDT errors, exact legs and angles
};

// One line edge (or a wall's foot) as it appears: its (lambda, zeta) in the
// robot frame (thesis eq. 4.3.9-4.3.10) and its image segment.
struct TruthEdge {
  std::string which;  // "centre", "near edge", "far edge", or "base" for a wall
  double lambda_mm, zeta_deg;
  bool in_image;
  std::array<double, 4> segment;  // x0, y0, x1, y1 in pixels, clipped to the image
  // The image length (px) of the parts of `segment` the lens really sees:
  // where the ray to the edge's floor point is not stopped by anything in
  // front of it (a robot, the ball). 0 when not in the image.
  double visible_px;
};

// How visible_px is measured: the segment is cut into pieces of at most this
// many pixels; a piece counts when the ray through its midpoint first hits
// something within kVisibleToleranceMm of the floor point it aims at.
constexpr double kVisibleStepPx = 0.25;
constexpr double kVisibleToleranceMm = 1.0;

struct TruthLine {
  int j;  // 1..11, the thesis's numbering
  std::string name, kind;
  std::vector<TruthEdge> edges;
};

struct TruthRobot {
  FieldPose pose;
  Team team;
  std::array<double, 2> contact_field_mm;  // nearest point of its footprint, field frame
  std::array<double, 2> contact_robot_mm;  // the same in the observer's robot frame
  bool contact_in_image;
  std::array<double, 2> contact_pixel;
};

struct TruthLandmark {
  std::string name;
  std::array<double, 2> pixel;  // where the middle of its two colours projects
};

struct Truth {
  FieldPose pose;
  CameraState actual;  // the actual head angles and legs: the frame was rendered at their core_resolution
  std::vector<TruthLine> lines;
  std::vector<TruthRobot> robots;
  std::vector<TruthLandmark> landmarks;
  bool ball_in_image = false;
  std::array<double, 2> ball_pixel{{0, 0}};
};

struct RenderRequest {
  FieldPose pose;
  CameraState reading;  // what the robot's encoders and posture table say
  SceneSpec scene;
  RenderSettings settings;
  std::uint64_t seed = 1;
};

struct RenderStats {
  int exact_pixels = 0;       // floor pixels averaged exactly (lines vs carpet)
  int uniform_pixels = 0;     // 4x4 samples all on one material
  int supersampled_pixels = 0;  // edge pixels averaged over 8x8 samples
};

// Renders; fails (with a message) when the camera state is impossible.
bool render(const RenderRequest& request, Frame* frame, Truth* truth, std::string* error,
            RenderStats* stats = nullptr);

// The coverage of painted line in the pixel (col, row) when all of it sees
// the field's floor, exactly (the projective image of the pixel's footprint
// clipped to the lines); false when a corner of the pixel misses the floor.
// `camera` is the observer's (make_camera), standing at `pose`.
bool floor_line_coverage(const World& world, const Camera& camera, const FieldPose& pose, int col, int row,
                         double* coverage);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_RENDER_HPP
