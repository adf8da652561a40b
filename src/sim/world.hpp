// The synthetic world the camera sees (host only, doubles): the field with its
// painted lines, sloped walls and landmarks (from the core's field table,
// include/turf/field.hpp), the room beyond, clutter, other robots and the
// ball; and the ray queries the renderer needs. Every size and colour that
// the thesis does not give is an assumption documented in docs/synthetic_camera.md.
#ifndef TURF_SIM_WORLD_HPP
#define TURF_SIM_WORLD_HPP

#include <cstdint>
#include <vector>

#include "turf/field.hpp"
#include "turf/robots.hpp"  // Team

namespace turf {
namespace sim {

constexpr double kPi = 3.14159265358979323846;

// Field line f as n . p = rho (mm) with n = (-sin kappa, cos kappa).
void field_line_normal(const FieldLine& f, double* nx, double* ny, double* rho);

struct Vec3 {
  double x, y, z;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// A pose on the field: the point below the midpoint of the front shoulders,
// and the heading theta from the field's x axis to the robot's forward axis.
struct FieldPose {
  double x_mm, y_mm, theta_deg;
};

struct OtherRobot {
  FieldPose pose;
  Team team;
};

// Everything a surface can be made of; each has one colour (colors.hpp).
enum class Material : std::uint8_t {
  carpet,        // dark green
  painted_line,  // white
  wall,          // white
  outer_floor,   // the floor beyond the walls
  room,          // the room's walls
  ceiling,
  robot_body,
  robot_leg,
  sticker_red,
  sticker_blue,
  ball,  // orange
  landmark_pink,
  landmark_sky_blue,
  landmark_green,
  landmark_yellow,
  landmark_pole,
  person_green,  // the thesis's failure case: dark green clothes behind a wall
  clutter_0,     // clutter palette: clutter_0 .. clutter_0 + kClutterColours - 1
  count = clutter_0 + 6,
};
constexpr int kClutterColours = 6;

// What stands beyond the walls and on the field.
struct SceneSpec {
  bool painted_lines = true;
  std::vector<OtherRobot> robots;
  bool ball = false;
  double ball_x_mm = 0, ball_y_mm = 0;
  int clutter = 6;            // boxes between the walls and the room's walls
  bool green_person = false;  // someone in dark green behind the wall
  std::uint64_t clutter_seed = 1;
};

// Fixed dimensions (mm) of the assumed world.
constexpr double kWallHeight = 100.0;  // the walls rise at 45 deg ...
constexpr double kWallRun = 100.0;     // ... over 100 mm outwards
constexpr double kLandmarkRadius = 50.0;
constexpr double kLandmarkPoleTop = 200.0, kLandmarkBandTop = 300.0, kLandmarkTop = 400.0;
constexpr double kBallRadius = 43.0;
constexpr double kRoomHalfX = 3000.0, kRoomHalfY = 2500.0, kRoomHeight = 2500.0;

// An upright box: centre (cx, cy), half extents along its own axes, its
// x axis at `yaw` radians from the field's, z from z0 to z1.
struct Box {
  double cx, cy, hx, hy, z0, z1, cos_yaw, sin_yaw;
  Material material;
  int robot;   // index of the robot it belongs to, or -1
  bool body;   // a robot's body: team stickers on its four sides and top
};

struct Cylinder {
  double x, y;
  Material top, bottom;
};

struct Wall {
  Vec3 base0, base1, top0, top1, normal;
};

struct Hit {
  double t;
  Material material;
  bool on_field;  // the field's floor (carpet or painted line), nothing in between
};

// A line on the field floor: |n . p - rho| <= half_width, inside the field.
struct Strip {
  double nx, ny, rho, half_width;
};

class World {
 public:
  explicit World(const SceneSpec& spec);

  // The nearest surface along origin + t dir, t > 0 (every ray hits the room).
  Hit intersect(const Vec3& origin, const Vec3& dir) const;

  // The field polygon (convex, counter-clockwise) and the painted strips.
  const std::vector<Vec3>& field_corners() const { return corners_; }
  const std::vector<Strip>& strips() const { return strips_; }
  bool inside_field(double x, double y) const;
  const std::vector<Box>& boxes() const { return boxes_; }
  const SceneSpec& spec() const { return spec_; }

 private:
  Material floor_material(double x, double y) const;
  SceneSpec spec_;
  std::vector<Vec3> corners_;       // at z = 0
  std::vector<double> wall_nx_, wall_ny_, wall_d_;  // field: nx x + ny y <= d
  std::vector<Wall> walls_;
  std::vector<Strip> strips_;
  std::vector<Cylinder> landmarks_;
  std::vector<Box> boxes_;
  std::vector<Vec3> robot_centres_;  // bounding spheres of the robots
};

// The other robots' geometry in their own frame (x right, y forward, z up).
struct RobotPart {
  double x0, x1, y0, y1, z0, z1;
  Material material;
  bool body;
};
constexpr int kRobotParts = 6;
extern const RobotPart kRobotPartsGeometry[kRobotParts];
constexpr double kRobotFootHalf = 12.5;   // legs are 25 x 25 mm
extern const double kRobotFeet[4][2];     // foot centres (x, y) in the robot's frame

// A point in a robot's frame (x right, y forward) to the field, and back
// (thesis eq. 4.3.5: robotTfield).
void robot_to_field(const FieldPose& pose, double xr, double yr, double* x, double* y);
void field_to_robot(const FieldPose& pose, double x, double y, double* xr, double* yr);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_WORLD_HPP
