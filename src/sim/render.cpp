#include "sim/render.hpp"

#include <algorithm>
#include <cmath>

#include "sim/colors.hpp"
#include "sim/random.hpp"
#include "sim/render_rig.hpp"
#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {

// Independent streams per purpose, so that a knob changes nothing else.
Random stream(std::uint64_t seed, std::uint64_t purpose) {
  Random r{seed * 0x2545F4914F6CDD1Dull ^ purpose};
  r.next();
  return r;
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

}  // namespace

CameraState core_resolution(const CameraState& s) {
  const HeadAngles head = head_angles(s);
  const LegHeights legs = leg_heights(s);
  const auto deg = [](Angle a) { return a.signed_bam() * (360.0 / 4294967296.0); };  // exact: 45 * 2^-29 a unit
  const auto mm = [](mm_q4 h) { return h / static_cast<double>(kMmOne); };
  CameraState out;
  out.tilt_deg = deg(head.tilt);
  out.pan_deg = deg(head.pan);
  out.roll_deg = deg(head.roll);
  out.legs_mm = {{mm(legs.h1), mm(legs.h2), mm(legs.h3)}};
  return out;
}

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

bool floor_line_coverage(const World& world, const Camera& camera, const FieldPose& pose, int col, int row,
                         double* coverage) {
  return line_coverage(world, make_rig(camera, pose), col, row, coverage);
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
  // Rendered at the resolution of the core's formats (q16 degrees, 1/16 mm),
  // so that the actual-camera diagnostic, which gives the core the actual
  // state of the side file in those formats, gives it exactly the state the
  // frame was rendered with.
  Camera camera{};
  const Status status = make_camera(core_resolution(actual), knobs.camera, &camera);
  if (status != Status::ok) {
    *error = std::string("impossible camera state: ") + status_name(status);
    return false;
  }
  const Rig rig = make_rig(camera, req.pose);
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
