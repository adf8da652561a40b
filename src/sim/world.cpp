#include "sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/random.hpp"
#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {

constexpr double kNoHit = 1e300;

double rad(double deg) { return deg * kPi / 180.0; }
double mm16(std::int32_t v) { return v / 65536.0; }

// Where a x + b y = c meets d x + e y = f.
Vec3 meet(double a, double b, double c, double d, double e, double f) {
  const double det = a * e - b * d;
  return Vec3{(c * e - b * f) / det, (a * f - c * d) / det, 0.0};
}

Material landmark_material(CdtBit bit) {
  switch (bit) {
    case kCdtPink: return Material::landmark_pink;
    case kCdtSkyBlue: return Material::landmark_sky_blue;
    case kCdtGreen: return Material::landmark_green;
    default: return Material::landmark_yellow;
  }
}

// The other robots' parts as boxes, and each robot's bounding sphere's centre.
void add_robots(const SceneSpec& spec, std::vector<Box>* boxes, std::vector<Vec3>* centres) {
  for (std::size_t r = 0; r < spec.robots.size(); ++r) {
    const FieldPose& p = spec.robots[r].pose;
    const double yaw = rad(p.theta_deg - 90.0);  // the robot's x axis (its right)
    for (const RobotPart& part : kRobotPartsGeometry) {
      double cx = 0, cy = 0;
      robot_to_field(p, (part.x0 + part.x1) / 2, (part.y0 + part.y1) / 2, &cx, &cy);
      boxes->push_back(Box{cx, cy, (part.x1 - part.x0) / 2, (part.y1 - part.y0) / 2, part.z0, part.z1, std::cos(yaw),
                           std::sin(yaw), part.material, static_cast<int>(r), part.body});
    }
    double cx = 0, cy = 0;
    robot_to_field(p, 0, -35, &cx, &cy);
    centres->push_back(Vec3{cx, cy, 90});
  }
}

// Clutter between the walls (100 mm beyond the boundary) and the room's
// walls: boxes of the palette's colours, placed by their own seed.
void add_clutter(const SceneSpec& spec, std::vector<Box>* boxes) {
  Random rng{spec.clutter_seed};
  const auto next = [&rng]() { return rng.uniform(); };
  for (int i = 0; i < spec.clutter; ++i) {
    // A point on a ring outside the field: angle around, distance beyond the walls.
    const double a = 2 * kPi * next();
    const double hx = 50 + 200 * next(), hy = 50 + 200 * next(), h = 150 + 1200 * next();
    double x = 2200 * std::cos(a), y = 1800 * std::sin(a);
    x = std::max(-kRoomHalfX + 300, std::min(kRoomHalfX - 300, x));
    y = std::max(-kRoomHalfY + 300, std::min(kRoomHalfY - 300, y));
    const double yaw = 2 * kPi * next();
    const auto colour = static_cast<Material>(static_cast<int>(Material::clutter_0) + i % kClutterColours);
    boxes->push_back(Box{x, y, hx, hy, 0, h, std::cos(yaw), std::sin(yaw), colour, -1, false});
  }
  if (spec.green_person) {  // behind touch line 1, facing the field
    boxes->push_back(Box{-300, 1250, 200, 120, 0, 1700, 1, 0, Material::person_green, -1, false});
  }
}

// A surface at t along the ray, when nearer than the best so far.
void take(double t, Material m, Hit* best) {
  if (t > 1e-9 && t < best->t) *best = Hit{t, m, false};
}

// The room: the ray leaves the box [-X, X] x [-Y, Y] x [0, H] somewhere.
void hit_room(const Vec3& o, const Vec3& d, Hit* best) {
  double t_exit = kNoHit;
  Material m = Material::room;
  const auto exit = [&](double dir, double pos, double bound, Material mat) {
    if (dir > 0) {
      const double t = (bound - pos) / dir;
      if (t < t_exit) {
        t_exit = t;
        m = mat;
      }
    }
  };
  exit(d.x, o.x, kRoomHalfX, Material::room);
  exit(-d.x, -o.x, kRoomHalfX, Material::room);
  exit(d.y, o.y, kRoomHalfY, Material::room);
  exit(-d.y, -o.y, kRoomHalfY, Material::room);
  exit(d.z, o.z, kRoomHeight, Material::ceiling);
  take(t_exit, m, best);
}

// The sloped walls: planar trapezoids.
void hit_walls(const std::vector<Wall>& walls, const Vec3& o, const Vec3& d, Hit* best) {
  for (const Wall& w : walls) {
    const double den = dot(w.normal, d);
    if (den == 0) continue;
    const double t = dot(w.normal, w.base0 - o) / den;
    if (t <= 1e-9 || t >= best->t) continue;
    const Vec3 p = o + t * d;
    if (p.z < 0 || p.z > kWallHeight) continue;
    // Between the two slanted side edges, measured along the base.
    const Vec3 e0 = w.top0 - w.base0, e1 = w.top1 - w.base1;
    if (dot(cross(e0, p - w.base0), w.normal) > 0 || dot(cross(p - w.base1, e1), w.normal) > 0) continue;
    *best = Hit{t, Material::wall, false};
  }
}

// The landmarks: vertical cylinders with a flat top.
void hit_landmarks(const std::vector<Cylinder>& landmarks, const Vec3& o, const Vec3& d, Hit* best) {
  for (const Cylinder& c : landmarks) {
    const double ox = o.x - c.x, oy = o.y - c.y;
    const double a = d.x * d.x + d.y * d.y, b = ox * d.x + oy * d.y;
    const double cc = ox * ox + oy * oy - kLandmarkRadius * kLandmarkRadius;
    const auto material_at = [&c](double z) {
      return z < kLandmarkPoleTop ? Material::landmark_pole : z < kLandmarkBandTop ? c.bottom : c.top;
    };
    if (a > 0) {
      const double disc = b * b - a * cc;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / a;
        const double z = o.z + t * d.z;
        if (t > 1e-9 && t < best->t && z >= 0 && z <= kLandmarkTop) take(t, material_at(z), best);
      }
    }
    if (d.z != 0) {  // the top disc
      const double t = (kLandmarkTop - o.z) / d.z;
      const double x = ox + t * d.x, y = oy + t * d.y;
      if (x * x + y * y <= kLandmarkRadius * kLandmarkRadius) take(t, c.top, best);
    }
  }
}

// The ray in a box's frame (rotated by -yaw about its centre).
struct BoxRay {
  double ox, oy, oz, dx, dy, dz;
};
BoxRay box_ray(const Box& box, const Vec3& o, const Vec3& d) {
  const double px = o.x - box.cx, py = o.y - box.cy;
  const double lox = px * box.cos_yaw + py * box.sin_yaw, loy = -px * box.sin_yaw + py * box.cos_yaw;
  const double ldx = d.x * box.cos_yaw + d.y * box.sin_yaw, ldy = -d.x * box.sin_yaw + d.y * box.cos_yaw;
  return BoxRay{lox, loy, o.z, ldx, ldy, d.z};
}

// Where the ray enters the box before t_max (slabs), and through which face:
// 0, 1: x faces; 2, 3: y faces; 4, 5: z faces (low, high). False when it
// misses, or starts inside the box.
bool enter_box(const Box& box, const BoxRay& r, double t_max, double* t_enter, int* face_entered) {
  double t0 = 1e-9, t1 = t_max;
  int face = -1;
  const double lo[3] = {-box.hx, -box.hy, box.z0}, hi[3] = {box.hx, box.hy, box.z1};
  const double orig[3] = {r.ox, r.oy, r.oz}, dir[3] = {r.dx, r.dy, r.dz};
  bool miss = false;
  for (int k = 0; k < 3 && !miss; ++k) {
    if (dir[k] == 0) {
      miss = orig[k] < lo[k] || orig[k] > hi[k];
      continue;
    }
    double ta = (lo[k] - orig[k]) / dir[k], tb = (hi[k] - orig[k]) / dir[k];
    int fa = 2 * k, fb = 2 * k + 1;
    if (ta > tb) {
      std::swap(ta, tb);
      std::swap(fa, fb);
    }
    if (ta > t0) {
      t0 = ta;
      face = fa;
    }
    t1 = std::min(t1, tb);
    miss = t0 > t1;
  }
  *t_enter = t0;
  *face_entered = face;
  return !miss && face >= 0;
}

// A robot's body: team stickers on all four sides and the top.
Material body_material(const Box& box, const BoxRay& r, double t0, int face, const SceneSpec& spec) {
  const double x = r.ox + t0 * r.dx, y = r.oy + t0 * r.dy, z = r.oz + t0 * r.dz;
  const bool side = (face == 0 || face == 1) && y > -65 && y < 55 && z > 80 && z < 130;
  const bool top = face == 5 && std::fabs(x) < 35 && y > -75 && y < 45;
  const bool end = (face == 2 || face == 3) && std::fabs(x) < 35 && z > 80 && z < 130;
  if (!(side || top || end)) return box.material;
  return spec.robots[static_cast<std::size_t>(box.robot)].team == Team::red ? Material::sticker_red
                                                                            : Material::sticker_blue;
}

// Boxes: robots' parts (behind a bounding-sphere test per robot: a robot's
// parts are consecutive) and clutter.
void hit_boxes(const std::vector<Box>& boxes, const std::vector<Vec3>& robot_centres, const SceneSpec& spec,
               const Vec3& o, const Vec3& d, Hit* best) {
  int sphere_robot = -1;
  bool sphere_hit = false;
  for (const Box& box : boxes) {
    if (box.robot >= 0) {
      if (box.robot != sphere_robot) {
        sphere_robot = box.robot;
        const Vec3 oc = o - robot_centres[static_cast<std::size_t>(box.robot)];
        const double a = dot(d, d), b = dot(oc, d), cc = dot(oc, oc) - 175.0 * 175.0;  // encloses every part
        sphere_hit = b * b - a * cc >= 0;
      }
      if (!sphere_hit) continue;
    }
    const BoxRay r = box_ray(box, o, d);
    double t0 = 0;
    int face = -1;
    if (!enter_box(box, r, best->t, &t0, &face)) continue;  // missed, or the origin is inside the box
    *best = Hit{t0, box.body ? body_material(box, r, t0, face, spec) : box.material, false};
  }
}

}  // namespace

void field_line_normal(const FieldLine& f, double* nx, double* ny, double* rho) {
  const double kappa = f.kappa.signed_bam() * (2.0 * kPi / 4294967296.0);
  *nx = -std::sin(kappa);
  *ny = std::cos(kappa);
  *rho = mm16(f.rho);
}

const RobotPart kRobotPartsGeometry[kRobotParts] = {
    {-45, 45, -160, 30, 70, 140, Material::robot_body, true},       // body
    {-30, 30, 30, 90, 120, 180, Material::robot_body, false},       // head
    {-55, -30, -12.5, 12.5, 0, 75, Material::robot_leg, false},     // left front leg
    {30, 55, -12.5, 12.5, 0, 75, Material::robot_leg, false},       // right front leg
    {-55, -30, -142.5, -117.5, 0, 75, Material::robot_leg, false},  // left rear leg
    {30, 55, -142.5, -117.5, 0, 75, Material::robot_leg, false},    // right rear leg
};
const double kRobotFeet[4][2] = {{-42.5, 0.0}, {42.5, 0.0}, {-42.5, -130.0}, {42.5, -130.0}};

void robot_to_field(const FieldPose& pose, double xr, double yr, double* x, double* y) {
  const double s = std::sin(rad(pose.theta_deg)), c = std::cos(rad(pose.theta_deg));
  *x = pose.x_mm + xr * s + yr * c;
  *y = pose.y_mm - xr * c + yr * s;
}

void field_to_robot(const FieldPose& pose, double x, double y, double* xr, double* yr) {
  const double s = std::sin(rad(pose.theta_deg)), c = std::cos(rad(pose.theta_deg));
  const double dx = x - pose.x_mm, dy = y - pose.y_mm;
  *xr = dx * s - dy * c;
  *yr = dx * c + dy * s;
}

World::World(const SceneSpec& spec) : spec_(spec) {
  // The walls in order around the field (counter-clockwise from touch line 1):
  // j = 1, 6, 3, 7, 2, 8, 4, 5 (spec sec. 1), each as n . p <= d with n outwards.
  const int order[8] = {0, 5, 2, 6, 1, 7, 3, 4};
  for (int k : order) {
    double nx = 0, ny = 0, rho = 0;
    field_line_normal(kFieldLines[k], &nx, &ny, &rho);
    if (rho < 0) {  // make the normal point away from the centre
      nx = -nx;
      ny = -ny;
      rho = -rho;
    }
    wall_nx_.push_back(nx);
    wall_ny_.push_back(ny);
    wall_d_.push_back(rho);
  }
  const std::size_t n = wall_d_.size();
  std::vector<Vec3> tops;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    corners_.push_back(meet(wall_nx_[i], wall_ny_[i], wall_d_[i], wall_nx_[j], wall_ny_[j], wall_d_[j]));
    Vec3 top = meet(wall_nx_[i], wall_ny_[i], wall_d_[i] + kWallRun, wall_nx_[j], wall_ny_[j], wall_d_[j] + kWallRun);
    top.z = kWallHeight;
    tops.push_back(top);
  }
  // Wall i runs from the corner before it to the corner after it.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    Wall w{corners_[prev], corners_[i], tops[prev], tops[i], {}};
    const Vec3 nrm = cross(w.base1 - w.base0, w.top0 - w.base0);
    const double len = std::sqrt(dot(nrm, nrm));
    w.normal = (1.0 / len) * nrm;
    walls_.push_back(w);
  }
  if (spec.painted_lines) {
    for (const FieldLine& f : kFieldLines) {
      if (f.kind != FeatureKind::line) continue;
      Strip s{};
      field_line_normal(f, &s.nx, &s.ny, &s.rho);
      s.half_width = mm16(kPaintedLineWidth) / 2.0;
      strips_.push_back(s);
    }
  }
  for (const Landmark& l : kLandmarks) {
    landmarks_.push_back(Cylinder{mm16(l.x), mm16(l.y), landmark_material(l.top), landmark_material(l.bottom)});
  }
  add_robots(spec, &boxes_, &robot_centres_);
  add_clutter(spec, &boxes_);
}

bool World::inside_field(double x, double y) const {
  for (std::size_t i = 0; i < wall_d_.size(); ++i) {
    if (wall_nx_[i] * x + wall_ny_[i] * y > wall_d_[i]) return false;
  }
  return true;
}

Material World::floor_material(double x, double y) const {
  if (!inside_field(x, y)) return Material::outer_floor;
  for (const Strip& s : strips_) {
    if (std::fabs(s.nx * x + s.ny * y - s.rho) <= s.half_width) return Material::painted_line;
  }
  return Material::carpet;
}

Hit World::intersect(const Vec3& o, const Vec3& d) const {
  Hit best{kNoHit, Material::room, false};
  hit_room(o, d, &best);
  // The floor.
  if (d.z < 0) {
    const double t = -o.z / d.z;
    if (t < best.t) {
      const double x = o.x + t * d.x, y = o.y + t * d.y;
      const Material m = floor_material(x, y);
      best = Hit{t, m, m != Material::outer_floor};
    }
  }
  hit_walls(walls_, o, d, &best);
  hit_landmarks(landmarks_, o, d, &best);
  // The ball.
  if (spec_.ball) {
    const Vec3 oc = o - Vec3{spec_.ball_x_mm, spec_.ball_y_mm, kBallRadius};
    const double a = dot(d, d), b = dot(oc, d), cc = dot(oc, oc) - kBallRadius * kBallRadius;
    const double disc = b * b - a * cc;
    if (disc >= 0) take((-b - std::sqrt(disc)) / a, Material::ball, &best);
  }
  hit_boxes(boxes_, robot_centres_, spec_, o, d, &best);
  return best;
}

}  // namespace sim
}  // namespace turf
