#include "sim/render.hpp"

#include <algorithm>
#include <cmath>

#include "sim/colors.hpp"
#include "sim/random.hpp"
#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {

constexpr double kFront = 1.0;  // mm: what counts as in front of the lens

double rad(double deg) { return deg * kPi / 180.0; }
double deg(double r) { return r * 180.0 / kPi; }

// Independent streams per purpose, so that a knob changes nothing else.
Random stream(std::uint64_t seed, std::uint64_t purpose) {
  Random r{seed * 0x2545F4914F6CDD1Dull ^ purpose};
  r.next();
  return r;
}

// The observing camera in the field: rays per image point, and back.
struct Rig {
  ref::Transform t;  // rTc
  FieldPose pose;
  CameraKind kind;
  Vec3 lens;  // in the field

  Vec3 to_field_direction(const Vec3& r) const {
    const double s = std::sin(rad(pose.theta_deg)), c = std::cos(rad(pose.theta_deg));
    return Vec3{r.x * s + r.y * c, -r.x * c + r.y * s, r.z};
  }
  Vec3 ray(double x_px, double y_px) const {
    double u = 0, v = 0;
    ref::camera_ray(kErs1100Camera, kind, x_px, y_px, &u, &v);
    const Vec3 cam{1.0, u, v};
    const Vec3 r{t.t[0][0] * cam.x + t.t[0][1] * cam.y + t.t[0][2] * cam.z,
                 t.t[1][0] * cam.x + t.t[1][1] * cam.y + t.t[1][2] * cam.z,
                 t.t[2][0] * cam.x + t.t[2][1] * cam.y + t.t[2][2] * cam.z};
    return to_field_direction(r);
  }
  // A field point to the image; false behind the lens.
  bool project(const Vec3& p, double* x_px, double* y_px) const {
    double xr = 0, yr = 0;
    field_to_robot(pose, p.x, p.y, &xr, &yr);
    const double pr[3] = {xr, yr, p.z};
    if (camera_x(p) < kFront) return false;
    return ref::project(t, kErs1100Camera, kind, pr, x_px, y_px) == Status::ok;
  }
  // Distance in front of the lens along the optical axis.
  double camera_x(const Vec3& p) const {
    double xr = 0, yr = 0;
    field_to_robot(pose, p.x, p.y, &xr, &yr);
    return t.t[0][0] * (xr - t.t[0][3]) + t.t[1][0] * (yr - t.t[1][3]) + t.t[2][0] * (p.z - t.t[2][3]);
  }
};

Rig make_rig(const ref::Transform& transform, const FieldPose& pose, CameraKind kind) {
  double lx = 0, ly = 0;
  robot_to_field(pose, transform.t[0][3], transform.t[1][3], &lx, &ly);
  return Rig{transform, pose, kind, Vec3{lx, ly, transform.t[2][3]}};
}

// Sutherland-Hodgman: keep the part of a polygon where a x + b y <= c.
std::vector<Vec3> clip(const std::vector<Vec3>& poly, double a, double b, double c) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % poly.size()];
    const double fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) out.push_back(p + (fp / (fp - fq)) * (q - p));
  }
  return out;
}

double polygon_area(const std::vector<std::array<double, 2>>& pts) {
  double a = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return std::fabs(a) / 2;
}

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

void compute_truth(const World& world, const Rig& rig, const RenderRequest& req, Truth* truth) {
  truth->pose = req.pose;
  truth->lines.clear();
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
    if (seen) truth->lines.push_back(line);
  }

  truth->robots.clear();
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
    truth->robots.push_back(t);
  }

  truth->landmarks.clear();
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
      truth->landmarks.push_back(TruthLandmark{l.name, {{px, py}}});
    }
  }
  truth->ball_in_image = false;
  if (req.scene.ball) {
    double px = 0, py = 0;
    if (rig.project(Vec3{req.scene.ball_x_mm, req.scene.ball_y_mm, kBallRadius}, &px, &py) && inside_image(px, py)) {
      truth->ball_in_image = true;
      truth->ball_pixel = {px, py};
    }
  }
}

}  // namespace

RenderSettings RenderSettings::clean() {
  RenderSettings s;
  s.y_noise = s.uv_noise = 0;
  s.cdt_error_rate = 0;
  s.leg_error_sd_mm = s.leg_error_max_mm = 0;
  s.head_noise_sd_deg = 0;
  return s;
}

namespace {

bool line_coverage(const World& world, const Rig& rig, int col, int row, double* coverage) {
  // The pixel's footprint on the floor: its four corners' rays.
  std::vector<Vec3> quad;
  const double cs[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (const auto& c : cs) {
    const Vec3 d = rig.ray(col + c[0], row + c[1]);
    if (d.z >= 0) return false;
    quad.push_back(rig.lens + (-rig.lens.z / d.z) * d);
  }
  double area = 0;
  for (const Strip& s : world.strips()) {
    std::vector<Vec3> poly = clip(quad, s.nx, s.ny, s.rho + s.half_width);
    poly = clip(poly, -s.nx, -s.ny, -(s.rho - s.half_width));
    if (poly.size() < 3) continue;
    // The projective map keeps straight edges straight: the clipped
    // polygon's image is the polygon of its vertices' images.
    std::vector<std::array<double, 2>> img;
    for (const Vec3& p : poly) {
      double x = 0, y = 0;
      if (!rig.project(p, &x, &y)) return false;
      img.push_back({x, y});
    }
    area += polygon_area(img);
  }
  *coverage = std::min(1.0, area);
  return true;
}

}  // namespace

bool floor_line_coverage(const World& world, const ref::Transform& transform, const FieldPose& pose, CameraKind kind,
                         int col, int row, double* coverage) {
  return line_coverage(world, make_rig(transform, pose, kind), col, row, coverage);
}

bool render(const RenderRequest& req, Frame* frame, Truth* truth, std::string* error, RenderStats* stats) {
  const RenderSettings& knobs = req.settings;
  // The actual camera: the reading plus encoder noise, the legs off the table.
  Random camera_rng = stream(req.seed, 1);
  CameraState actual = req.reading;
  actual.tilt_deg += knobs.head_noise_sd_deg * camera_rng.normal();
  actual.pan_deg += knobs.head_noise_sd_deg * camera_rng.normal();
  actual.roll_deg += knobs.head_noise_sd_deg * camera_rng.normal();
  for (double& h : actual.legs_mm) {
    const double e = knobs.leg_error_sd_mm * camera_rng.normal();
    h += std::max(-knobs.leg_error_max_mm, std::min(knobs.leg_error_max_mm, e));
  }
  ref::Transform transform{};
  const Status status = ref::camera_transform(kErs1100, head_angles(actual), leg_heights(actual), &transform);
  if (status != Status::ok) {
    *error = std::string("impossible camera state: ") + status_name(status);
    return false;
  }
  const Rig rig = make_rig(transform, req.pose, knobs.camera);
  const World world(req.scene);
  RenderStats local{};

  Random noise = stream(req.seed, 2);
  for (int row = 0; row < kImageHeight; ++row) {
    for (int col = 0; col < kImageWidth; ++col) {
      // 4 x 4 samples first; the pixel is the area average of what it sees.
      bool all_floor = true, uniform = true;
      Material first = Material::room;
      for (int k = 0; k < 16; ++k) {
        const double x = col - 0.5 + (k % 4 + 0.5) / 4, y = row - 0.5 + (k / 4 + 0.5) / 4;
        const Hit h = world.intersect(rig.lens, rig.ray(x, y));
        if (k == 0) first = h.material;
        all_floor = all_floor && h.on_field;
        uniform = uniform && h.material == first;
      }
      Yuv c{0, 0, 0};
      double coverage = 0;
      if (all_floor && line_coverage(world, rig, col, row, &coverage)) {
        const Yuv a = material_colour(Material::carpet), b = material_colour(Material::painted_line);
        c = Yuv{a.y + coverage * (b.y - a.y), a.u + coverage * (b.u - a.u), a.v + coverage * (b.v - a.v)};
        ++local.exact_pixels;
      } else if (uniform) {
        c = material_colour(first);
        ++local.uniform_pixels;
      } else {
        for (int k = 0; k < 64; ++k) {
          const double x = col - 0.5 + (k % 8 + 0.5) / 8, y = row - 0.5 + (k / 8 + 0.5) / 8;
          const Yuv s = material_colour(world.intersect(rig.lens, rig.ray(x, y)).material);
          c = Yuv{c.y + s.y / 64, c.u + s.u / 64, c.v + s.v / 64};
        }
        ++local.supersampled_pixels;
      }
      // The camera's noise, then the CDT's thresholds and its errors.
      const auto level = [](double v) {
        return static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, std::floor(v + 0.5))));
      };
      const std::uint8_t y = level(c.y + knobs.y_noise * noise.normal());
      const std::uint8_t u = level(c.u + knobs.uv_noise * noise.normal());
      const std::uint8_t v = level(c.v + knobs.uv_noise * noise.normal());
      std::uint8_t cdt = cdt_classify(y, u, v);
      if (knobs.cdt_error_rate > 0 && noise.uniform() < knobs.cdt_error_rate) {
        cdt = static_cast<std::uint8_t>(cdt ^ (1u << (noise.next() % 8)));
      }
      frame->y[row][col] = y;
      frame->u[row][col] = u;
      frame->v[row][col] = v;
      frame->c[row][col] = cdt;
    }
  }
  truth->actual = actual;
  compute_truth(world, rig, req, truth);
  if (stats != nullptr) *stats = local;
  return true;
}

}  // namespace sim
}  // namespace turf
