// The synthetic camera (src/sim): exact area averages at painted-line edges,
// ground truth consistent with the reference geometry, what the lens sees.
// Determinism, the scenarios and the camera-effect knobs are in
// tests/test_synthetic_camera_requests.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/camera_geometry.hpp"
#include "sim/colors.hpp"
#include "sim/corpus.hpp"
#include "sim/render.hpp"
#include "synthetic_camera_fixtures.hpp"

namespace turf {
namespace sim {
namespace {

ref::Transform actual_transform(const Truth& truth) {
  const auto q16 = [](double d) { return static_cast<std::int32_t>(std::floor(d * 65536.0 + 0.5)); };
  const auto q4 = [](double mm) { return static_cast<mm_q4>(std::floor(mm * 16 + 0.5)); };
  ref::Transform t{};
  const HeadAngles head = head_angles_from_deg_q16(q16(truth.actual.tilt_deg), q16(truth.actual.pan_deg),
                                                   q16(truth.actual.roll_deg));
  const LegHeights legs{q4(truth.actual.legs_mm[0]), q4(truth.actual.legs_mm[1]), q4(truth.actual.legs_mm[2])};
  EXPECT_EQ(ref::camera_transform(kErs1100, head, legs, &t), Status::ok);
  return t;
}

// The image of a floor line n . p = rho (field frame) as a x + b y = c in
// pixels, through the two farthest-apart points of it in front of the lens
// (among points 100 mm apart), projected with the reference geometry.
void image_line(const ref::Transform& t, const FieldPose& pose, double nx, double ny, double rho, double* a, double* b,
                double* c) {
  const double off = nx * pose.x_mm + ny * pose.y_mm - rho;
  const double fx = pose.x_mm - off * nx, fy = pose.y_mm - off * ny;  // foot of the perpendicular
  double px[2] = {0, 0}, py[2] = {0, 0};
  bool first = true;
  for (double s = -3000; s <= 3000; s += 100) {
    double xr = 0, yr = 0, x = 0, y = 0;
    field_to_robot(pose, fx - s * ny, fy + s * nx, &xr, &yr);
    const double p[3] = {xr, yr, 0};
    if (ref::project(t, kErs1100Camera, CameraKind::pinhole, p, &x, &y) != Status::ok) continue;
    if (first) {
      px[0] = x;
      py[0] = y;
      first = false;
    }
    px[1] = x;
    py[1] = y;
  }
  ASSERT_FALSE(first);
  *a = py[1] - py[0];
  *b = px[0] - px[1];
  *c = *a * px[0] + *b * py[0];
}

// Area of the unit pixel square around (col, row) on the white side of both
// image lines (a x + b y <= c after orienting each), by exact polygon
// clipping in the image: independent of the renderer, which clips the
// pixel's footprint on the floor instead.
double strip_area(int col, int row, const double (&lines)[2][3]) {
  std::vector<std::array<double, 2>> poly = {
      {col - 0.5, row - 0.5}, {col + 0.5, row - 0.5}, {col + 0.5, row + 0.5}, {col - 0.5, row + 0.5}};
  for (const auto& l : lines) {
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const double fp = l[0] * p[0] + l[1] * p[1] - l[2], fq = l[0] * q[0] + l[1] * q[1] - l[2];
      if (fp <= 0) out.push_back(p);
      if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
        const double t = fp / (fp - fq);
        out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
      }
    }
    poly = out;
  }
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    area += p[0] * q[1] - q[0] * p[1];
  }
  return std::fabs(area) / 2;
}

// Every sample of the pixel (corners and a 5 x 5 grid) sees the field's floor.
bool floor_pixel(const World& world, const ref::Transform& t, const FieldPose& pose, int col, int row) {
  const double th = pose.theta_deg * M_PI / 180;
  double lx = 0, ly = 0;
  robot_to_field(pose, t.t[0][3], t.t[1][3], &lx, &ly);
  const Vec3 lens{lx, ly, t.t[2][3]};
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) {
      double u = 0, v = 0;
      ref::camera_ray(kErs1100Camera, CameraKind::pinhole, col - 0.5 + i / 4.0, row - 0.5 + j / 4.0, &u, &v);
      const double r[3] = {t.t[0][0] + t.t[0][1] * u + t.t[0][2] * v, t.t[1][0] + t.t[1][1] * u + t.t[1][2] * v,
                           t.t[2][0] + t.t[2][1] * u + t.t[2][2] * v};
      const Vec3 d{r[0] * std::sin(th) + r[1] * std::cos(th), -r[0] * std::cos(th) + r[1] * std::sin(th), r[2]};
      if (!world.intersect(lens, d).on_field) return false;
    }
  }
  return true;
}

TEST(SyntheticCamera, LineEdgePixelsAreTrueAreaAverages) {
  const Yuv carpet = material_colour(Material::carpet), white = material_colour(Material::painted_line);
  double worst = 0;
  int edge_pixels = 0;
  for (double tilt : {-30.0, -10.0}) {
    for (double pan : {-20.0, 25.0}) {
      const RenderRequest req = line400(tilt, pan, RenderSettings::clean());
      Frame frame{};
      Truth truth;
      std::string error;
      ASSERT_TRUE(render(req, &frame, &truth, &error)) << error;
      const ref::Transform t = actual_transform(truth);
      // Penalty line 1 is x = -950 (n = (-1, 0), rho = 950), 25 mm wide.
      double lines[2][3];
      for (int e = 0; e < 2; ++e) image_line(t, req.pose, -1, 0, 950 + (e ? 12.5 : -12.5), &lines[e][0], &lines[e][1], &lines[e][2]);
      // Orient each line so that the image of the centre line is inside.
      double cx = 0, cy = 0, xr = 0, yr = 0;
      field_to_robot(req.pose, -950, 0, &xr, &yr);
      const double centre[3] = {xr, yr, 0};
      ASSERT_EQ(ref::project(t, kErs1100Camera, CameraKind::pinhole, centre, &cx, &cy), Status::ok);
      for (auto& l : lines) {
        if (l[0] * cx + l[1] * cy - l[2] > 0) {
          for (double& v : l) v = -v;
        }
      }
      const World world(req.scene);
      for (int row = 0; row < kImageHeight; ++row) {
        for (int col = 0; col < kImageWidth; ++col) {
          const double exact = strip_area(col, row, lines);
          if (exact <= 0.01 || exact >= 0.99 || !floor_pixel(world, t, req.pose, col, row)) continue;
          const double from_luminance = (frame.y[row][col] - carpet.y) / (white.y - carpet.y);
          worst = std::fmax(worst, std::fabs(from_luminance - exact));
          ++edge_pixels;
        }
      }
    }
  }
  std::printf("  %d painted-line edge pixels: worst |white fraction from Y - exact area| = %.4f (allowed 1/64)\n",
              edge_pixels, worst);
  EXPECT_GT(edge_pixels, 100);
  EXPECT_LE(worst, 1.0 / 64);
}

// Every truth edge's image segment, sampled and taken back to the field
// through the reference geometry with the actual camera, lies on that edge.
TEST(SyntheticCamera, TruthSegmentsProjectOntoTheirEdges) {
  const std::vector<CorpusFrame> corpus = corpus_frames(3, RenderSettings::thesis_conditions());
  double worst = 0;
  int samples = 0, edges = 0;
  for (std::size_t i = 0; i < corpus.size(); i += 137) {  // 20 frames, every scenario
    Frame frame{};
    Truth truth;
    std::string error;
    ASSERT_TRUE(render(corpus[i].request, &frame, &truth, &error)) << error;
    const ref::Transform t = actual_transform(truth);
    for (const TruthLine& line : truth.lines) {
      for (const TruthEdge& e : line.edges) {
        if (!e.in_image) continue;
        ++edges;
        // The edge in the robot frame: points p with p . n = lambda, n the
        // direction of its foot of the perpendicular (eq. 4.3.9-4.3.10).
        const double z = e.zeta_deg * M_PI / 180, nx = -std::sin(z), ny = std::cos(z);
        for (int k = 0; k <= 10; ++k) {
          const double x = e.segment[0] + (e.segment[2] - e.segment[0]) * k / 10.0;
          const double y = e.segment[1] + (e.segment[3] - e.segment[1]) * k / 10.0;
          double gx = 0, gy = 0;
          const Status s = ref::ground_point(t, kErs1100Camera, CameraKind::pinhole, x, y, &gx, &gy);
          if (s != Status::ok) continue;  // an end on the horizon
          worst = std::fmax(worst, std::fabs(gx * nx + gy * ny - e.lambda_mm));
          ++samples;
        }
      }
    }
  }
  std::printf("  %d truth edges, %d points: worst distance from the edge %.2e mm (allowed 2 mm)\n", edges, samples,
              worst);
  EXPECT_GT(edges, 50);
  EXPECT_LE(worst, 2.0);
}

// The part of segment s (x0, y0, x1, y1) inside the rectangle [x0, x1] x [y0, y1]: its length.
double length_inside(const std::array<double, 4>& s, double rx0, double ry0, double rx1, double ry1) {
  const double dx = s[2] - s[0], dy = s[3] - s[1];
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {s[0] - rx0, rx1 - s[0], s[1] - ry0, ry1 - s[1]};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return 0;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, r);
    if (p[k] > 0) t1 = std::min(t1, r);
  }
  return t1 > t0 ? (t1 - t0) * std::hypot(dx, dy) : 0;
}

const TruthEdge* find_edge(const Truth& truth, int j, const std::string& which) {
  for (const TruthLine& l : truth.lines) {
    if (l.j != j) continue;
    for (const TruthEdge& e : l.edges) {
      if (e.which == which) return &e;
    }
  }
  return nullptr;
}

// TruthEdge::visible_px: with nothing on the field every edge in the image
// is fully visible; a robot standing between the lens and a line hides a
// part of it no longer than the line's stretch inside the robot's image
// (the bounding rectangle of its parts' projected corners, computed here
// independently of the renderer's ray casting); a robot beyond the line
// hides nothing of it.
TEST(SyntheticCamera, VisiblePxCountsOnlyWhatTheLensSees) {
  int edges = 0;
  for (double pan : {-30.0, 0.0, 30.0}) {
    for (double tilt : {-30.0, -15.0, 0.0}) {
      Frame f{};
      Truth t;
      std::string error;
      ASSERT_TRUE(render(line400(tilt, pan, RenderSettings::clean()), &f, &t, &error)) << error;
      for (const TruthLine& l : t.lines) {
        for (const TruthEdge& e : l.edges) {
          const double length = std::hypot(e.segment[2] - e.segment[0], e.segment[3] - e.segment[1]);
          if (!e.in_image) {
            EXPECT_EQ(e.visible_px, 0.0);
            continue;
          }
          ++edges;
          EXPECT_NEAR(e.visible_px, length, 1e-9) << l.name << " " << e.which << " tilt " << tilt << " pan " << pan;
        }
      }
    }
  }
  EXPECT_GT(edges, 10);

  // line400, tilt -15, pan 0: the robot looks at penalty line 1 (x = -950)
  // ahead and to the right; a robot across the view halfway there, then one
  // 200 mm beyond the line.
  RenderRequest req = line400(-15, 0, RenderSettings::clean());
  Frame f{};
  Truth free_view, blocked, beyond;
  std::string error;
  ASSERT_TRUE(render(req, &f, &free_view, &error)) << error;
  const OtherRobot robot{FieldPose{-850, -20, 90}, Team::red};
  req.scene.robots = {robot};
  ASSERT_TRUE(render(req, &f, &blocked, &error)) << error;
  req.scene.robots = {OtherRobot{FieldPose{-1150, -20, 90}, Team::blue}};
  ASSERT_TRUE(render(req, &f, &beyond, &error)) << error;

  const ref::Transform t = actual_transform(blocked);
  double rx0 = 1e300, ry0 = 1e300, rx1 = -1e300, ry1 = -1e300;
  for (const RobotPart& part : kRobotPartsGeometry) {
    for (double x : {part.x0, part.x1}) {
      for (double y : {part.y0, part.y1}) {
        for (double z : {part.z0, part.z1}) {
          double fx = 0, fy = 0, xr = 0, yr = 0, px = 0, py = 0;
          robot_to_field(robot.pose, x, y, &fx, &fy);
          field_to_robot(req.pose, fx, fy, &xr, &yr);
          const double p[3] = {xr, yr, z};
          ASSERT_EQ(ref::project(t, kErs1100Camera, CameraKind::pinhole, p, &px, &py), Status::ok);
          rx0 = std::min(rx0, px);
          ry0 = std::min(ry0, py);
          rx1 = std::max(rx1, px);
          ry1 = std::max(ry1, py);
        }
      }
    }
  }
  for (const char* which : {"near edge", "centre", "far edge"}) {
    const TruthEdge* a = find_edge(free_view, 9, which);
    const TruthEdge* b = find_edge(blocked, 9, which);
    const TruthEdge* c = find_edge(beyond, 9, which);
    ASSERT_TRUE(a != nullptr && b != nullptr && c != nullptr) << which;
    ASSERT_TRUE(a->in_image && b->in_image && c->in_image) << which;
    const double length = std::hypot(b->segment[2] - b->segment[0], b->segment[3] - b->segment[1]);
    const double hidden = length - b->visible_px;
    const double inside = length_inside(b->segment, rx0, ry0, rx1, ry1);
    std::printf("  penalty line 1, %s: %.1f px long, %.1f px visible behind a robot (its image spans %.1f px of it), "
                "%.1f px with a robot beyond the line\n",
                which, length, b->visible_px, inside, c->visible_px);
    EXPECT_NEAR(a->visible_px, length, 1e-9) << which;
    EXPECT_GT(hidden, 10.0) << which << ": the robot hides a stretch of the line";
    EXPECT_GT(b->visible_px, 10.0) << which << ": the line reaches out beside the robot";
    EXPECT_LE(hidden, inside + kVisibleStepPx) << which << ": only the robot's image hides anything";
    EXPECT_NEAR(c->visible_px, length, 1e-9) << which << ": a robot beyond the line hides none of it";
  }
}

}  // namespace
}  // namespace sim
}  // namespace turf
