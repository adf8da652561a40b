// The synthetic camera's ground truth (render.hpp's Truth): each line edge's
// (lambda, zeta) and image segment with the part the lens really sees, the
// other robots' contact points, the landmarks and the ball in the image; and
// the side file that carries it.
#include <algorithm>
#include <cmath>

#include "sim/render_rig.hpp"
#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {

double deg(double r) { return r * 180.0 / kPi; }

// Liang-Barsky: the part of segment (x0, y0)-(x1, y1) inside the image.
bool clip_to_image(std::array<double, 4>* s) {
  const double x0 = (*s)[0], y0 = (*s)[1], dx = (*s)[2] - x0, dy = (*s)[3] - y0;
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 + 0.5, kImageWidth - 0.5 - x0, y0 + 0.5, kImageHeight - 0.5 - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return false;
  }
  *s = {x0 + t0 * dx, y0 + t0 * dy, x0 + t1 * dx, y0 + t1 * dy};
  return true;
}

// The image of the floor segment a-b: the part in front of the lens,
// projected, then clipped to the image.
bool image_segment(const Rig& rig, const Vec3& a, const Vec3& b, std::array<double, 4>* out) {
  double ca = rig.camera_x(a), cb = rig.camera_x(b);
  Vec3 p = a, q = b;
  // Clipped to twice the margin: a point clipped to exactly kFront can round
  // to just behind it and fail project().
  const double clip_at = 2 * kFront;
  if (ca < clip_at && cb < clip_at) return false;
  if (ca < clip_at) p = a + ((clip_at - ca) / (cb - ca)) * (b - a);
  if (cb < clip_at) q = a + ((clip_at - ca) / (cb - ca)) * (b - a);
  std::array<double, 4> s{};
  if (!rig.project(p, &s[0], &s[1]) || !rig.project(q, &s[2], &s[3])) return false;
  if (!clip_to_image(&s)) return false;
  *out = s;
  return true;
}

// The part of the line n . p = rho inside the field polygon.
bool line_in_field(const World& world, double nx, double ny, double rho, Vec3* a, Vec3* b) {
  const Vec3 base{rho * nx, rho * ny, 0}, dir{-ny, nx, 0};
  double s0 = -1e9, s1 = 1e9;
  const auto& c = world.field_corners();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c[i];
    const Vec3& q = c[(i + 1) % c.size()];
    // Inside is to the left of p -> q (counter-clockwise polygon).
    const double ex = q.x - p.x, ey = q.y - p.y;
    const double f0 = ex * (base.y - p.y) - ey * (base.x - p.x);  // >= 0 inside
    const double f1 = ex * dir.y - ey * dir.x;
    const double tol = 1e-6 * std::hypot(ex, ey);
    if (std::fabs(f1) < 1e-12) {
      if (f0 < -tol) return false;
      continue;
    }
    const double s = -(f0 + tol) / f1;
    if (f1 > 0) {
      s0 = std::max(s0, s);
    } else {
      s1 = std::min(s1, s);
    }
  }
  if (s0 >= s1) return false;
  *a = base + s0 * dir;
  *b = base + s1 * dir;
  return true;
}

// The image length of the parts of the floor segment's image s that the lens
// really sees (TruthEdge::visible_px): s in pieces of at most kVisibleStepPx,
// the ray through each piece's midpoint cast into the world; the piece counts
// when the first thing it hits lies within kVisibleToleranceMm of its floor
// point (for a wall's foot that may be the wall itself, at the foot).
double visible_length(const World& world, const Rig& rig, const std::array<double, 4>& s) {
  const double dx = s[2] - s[0], dy = s[3] - s[1];
  const double length = std::hypot(dx, dy);
  if (length == 0) return 0;
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / kVisibleStepPx)));
  int seen = 0;
  for (int k = 0; k < pieces; ++k) {
    const double f = (k + 0.5) / pieces;
    const Vec3 d = rig.ray(s[0] + f * dx, s[1] + f * dy);
    if (d.z >= 0) continue;  // no floor point (cannot happen inside a floor segment's image)
    const double t_floor = -rig.lens.z / d.z;
    const Hit h = world.intersect(rig.lens, d);
    if (std::fabs(t_floor - h.t) * std::sqrt(dot(d, d)) <= kVisibleToleranceMm) ++seen;
  }
  return length * seen / pieces;
}

TruthEdge make_edge(const World& world, const Rig& rig, const FieldPose& pose, const std::string& which, double nx,
                    double ny, double rho) {
  TruthEdge e{which, 0, 0, false, {{0, 0, 0, 0}}, 0};
  // (lambda, zeta) of the robot against this line (eq. 4.3.7-4.3.10): the foot
  // of the perpendicular from the robot, in the robot's frame.
  const double off = nx * pose.x_mm + ny * pose.y_mm - rho;
  double fx = 0, fy = 0;
  field_to_robot(pose, pose.x_mm - off * nx, pose.y_mm - off * ny, &fx, &fy);
  e.lambda_mm = std::hypot(fx, fy);
  e.zeta_deg = deg(std::atan2(-fx, fy));
  Vec3 a{}, b{};
  if (line_in_field(world, nx, ny, rho, &a, &b)) e.in_image = image_segment(rig, a, b, &e.segment);
  if (e.in_image) e.visible_px = visible_length(world, rig, e.segment);
  return e;
}

// The projections of a box's corners that are in front of the lens: true
// when their bounding rectangle meets the image.
bool box_in_image(const Rig& rig, const std::vector<Vec3>& corners) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  bool any = false;
  for (const Vec3& c : corners) {
    double x = 0, y = 0;
    if (!rig.project(c, &x, &y)) continue;
    any = true;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return any && x1 >= -0.5 && x0 <= kImageWidth - 0.5 && y1 >= -0.5 && y0 <= kImageHeight - 0.5;
}

bool inside_image(double x, double y) {
  return x >= -0.5 && x <= kImageWidth - 0.5 && y >= -0.5 && y <= kImageHeight - 0.5;
}

// The field's walls and lines with an edge in the image.
std::vector<TruthLine> truth_lines(const World& world, const Rig& rig, const RenderRequest& req) {
  std::vector<TruthLine> lines;
  for (int j = 0; j < kFieldLineCount; ++j) {
    const FieldLine& f = kFieldLines[j];
    const double kappa = f.kappa.signed_bam() * (2.0 * kPi / 4294967296.0);
    const double nx = -std::sin(kappa), ny = std::cos(kappa), rho = f.rho / 65536.0;
    TruthLine line{j + 1, f.name, f.kind == FeatureKind::wall ? "wall" : "line", {}};
    if (f.kind == FeatureKind::wall) {
      line.edges.push_back(make_edge(world, rig, req.pose, "base", nx, ny, rho));
    } else if (req.scene.painted_lines) {
      const double half = kPaintedLineWidth / 65536.0 / 2;
      TruthEdge lo = make_edge(world, rig, req.pose, "edge", nx, ny, rho - half);
      TruthEdge hi = make_edge(world, rig, req.pose, "edge", nx, ny, rho + half);
      lo.which = lo.lambda_mm <= hi.lambda_mm ? "near edge" : "far edge";
      hi.which = lo.lambda_mm <= hi.lambda_mm ? "far edge" : "near edge";
      line.edges.push_back(make_edge(world, rig, req.pose, "centre", nx, ny, rho));
      line.edges.push_back(lo);
      line.edges.push_back(hi);
    } else {
      continue;
    }
    bool seen = false;
    for (const TruthEdge& e : line.edges) seen = seen || e.in_image;
    if (seen) lines.push_back(line);
  }
  return lines;
}

// The other robots in the image, with the point of their footprint nearest
// to the observer's lens.
std::vector<TruthRobot> truth_robots(const Rig& rig, const RenderRequest& req) {
  std::vector<TruthRobot> robots;
  for (const OtherRobot& r : req.scene.robots) {
    std::vector<Vec3> corners;
    for (double x : {-55.0, 55.0}) {
      for (double y : {-160.0, 90.0}) {
        for (double z : {0.0, 180.0}) {
          double fx = 0, fy = 0;
          robot_to_field(r.pose, x, y, &fx, &fy);
          corners.push_back(Vec3{fx, fy, z});
        }
      }
    }
    if (!box_in_image(rig, corners)) continue;
    // The point of its footprint (four 25 x 25 mm feet) nearest to the point
    // on the field below the observer's lens.
    double lx = 0, ly = 0, best = 1e300;
    field_to_robot(r.pose, rig.lens.x, rig.lens.y, &lx, &ly);
    TruthRobot t{r.pose, r.team, {{0, 0}}, {{0, 0}}, false, {{0, 0}}};
    for (const auto& foot : kRobotFeet) {
      const double cx = std::max(foot[0] - kRobotFootHalf, std::min(foot[0] + kRobotFootHalf, lx));
      const double cy = std::max(foot[1] - kRobotFootHalf, std::min(foot[1] + kRobotFootHalf, ly));
      const double d = std::hypot(cx - lx, cy - ly);
      if (d < best) {
        best = d;
        robot_to_field(r.pose, cx, cy, &t.contact_field_mm[0], &t.contact_field_mm[1]);
      }
    }
    field_to_robot(req.pose, t.contact_field_mm[0], t.contact_field_mm[1], &t.contact_robot_mm[0],
                   &t.contact_robot_mm[1]);
    double px = 0, py = 0;
    if (rig.project(Vec3{t.contact_field_mm[0], t.contact_field_mm[1], 0}, &px, &py) && inside_image(px, py)) {
      t.contact_in_image = true;
      t.contact_pixel = {px, py};
    }
    robots.push_back(t);
  }
  return robots;
}

// The landmarks in the image, at the middle of their two colours.
std::vector<TruthLandmark> truth_landmarks(const Rig& rig) {
  std::vector<TruthLandmark> landmarks;
  for (const Landmark& l : kLandmarks) {
    const double x = l.x / 65536.0, y = l.y / 65536.0;
    std::vector<Vec3> corners;
    for (double dx : {-kLandmarkRadius, kLandmarkRadius}) {
      for (double dy : {-kLandmarkRadius, kLandmarkRadius}) {
        for (double z : {0.0, kLandmarkTop}) corners.push_back(Vec3{x + dx, y + dy, z});
      }
    }
    double px = 0, py = 0;
    if (box_in_image(rig, corners) && rig.project(Vec3{x, y, kLandmarkBandTop}, &px, &py)) {
      landmarks.push_back(TruthLandmark{l.name, {{px, py}}});
    }
  }
  return landmarks;
}

}  // namespace

void compute_truth(const World& world, const Rig& rig, const RenderRequest& req, Truth* truth) {
  truth->pose = req.pose;
  truth->lines = truth_lines(world, rig, req);
  truth->robots = truth_robots(rig, req);
  truth->landmarks = truth_landmarks(rig);
  truth->ball_in_image = false;
  if (req.scene.ball) {
    double px = 0, py = 0;
    if (rig.project(Vec3{req.scene.ball_x_mm, req.scene.ball_y_mm, kBallRadius}, &px, &py) && inside_image(px, py)) {
      truth->ball_in_image = true;
      truth->ball_pixel = {px, py};
    }
  }
}

}  // namespace sim
}  // namespace turf
