#include "eval/field_picture.hpp"

#include <cmath>

#include "host/png.hpp"
#include "sim/view.hpp"
#include "turf/field.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace eval {

using host::Canvas;
using host::Rgb;

namespace {

// The picture spans x in [-1500, 1500], y in [-1250, 1250] mm at kScale px/mm.
constexpr double kScale = 0.3, kHalfX = 1500, kHalfY = 1250;
constexpr Rgb kOutside{90, 90, 90}, kCarpet{30, 110, 50}, kWhite{245, 245, 245}, kTruth{0, 0, 0},
    kEstimate{230, 30, 30}, kCloud{120, 200, 255}, kObserved{255, 220, 0}, kRobot{40, 60, 200},
    kLookDown{255, 150, 40}, kLookUp{200, 60, 220};

double px(double x_mm) { return (x_mm + kHalfX) * kScale; }
double py(double y_mm) { return (kHalfY - y_mm) * kScale; }
double mm_x(int col) { return (col + 0.5) / kScale - kHalfX; }
double mm_y(int row) { return kHalfY - (row + 0.5) / kScale; }

Rgb landmark_colour(CdtBit c) {
  switch (c) {
    case kCdtPink: return Rgb{255, 120, 190};
    case kCdtSkyBlue: return Rgb{120, 200, 255};
    case kCdtGreen: return Rgb{40, 200, 60};
    default: return Rgb{250, 230, 40};
  }
}

void path(Canvas* canvas, const std::vector<sim::FieldPose>& poses, Rgb c) {
  for (std::size_t k = 1; k < poses.size(); ++k) {
    canvas->line(px(poses[k - 1].x_mm), py(poses[k - 1].y_mm), px(poses[k].x_mm), py(poses[k].y_mm), 2.0, c);
  }
}

// A pose's marker: a dot and a short stroke along its heading.
void marker(Canvas* canvas, const sim::FieldPose& p, Rgb c) {
  const double a = p.theta_deg * sim::kPi / 180.0;
  canvas->fill_rect(static_cast<int>(px(p.x_mm)) - 3, static_cast<int>(py(p.y_mm)) - 3,
                    static_cast<int>(px(p.x_mm)) + 3, static_cast<int>(py(p.y_mm)) + 3, c);
  canvas->line(px(p.x_mm), py(p.y_mm), px(p.x_mm + 150 * std::cos(a)), py(p.y_mm + 150 * std::sin(a)), 2.0, c);
}

}  // namespace

bool write_field_picture(const std::string& out, const sim::ReturnRun& run, const std::vector<sim::FieldPose>& robots,
                         int clouds, std::string* error) {
  Canvas canvas(static_cast<int>(2 * kHalfX * kScale), static_cast<int>(2 * kHalfY * kScale), kOutside);
  for (int row = 0; row < canvas.height(); ++row) {
    for (int col = 0; col < canvas.width(); ++col) {
      const double x = mm_x(col), y = mm_y(row);
      if (!inside_field(sim::q4_of_mm(x), sim::q4_of_mm(y))) continue;
      bool painted = false;
      for (int j = 0; j < kFieldLineCount; ++j) {
        painted = painted || (kFieldLines[j].kind == FeatureKind::line && sim::distance_to_feature_mm(j, x, y) <= 12.5);
      }
      bool robot = false;
      for (const sim::FieldPose& r : robots) {
        double nx = 0, ny = 0;
        sim::nearest_footprint_point(r, x, y, &nx, &ny);
        robot = robot || std::hypot(nx - x, ny - y) < 0.5;  // inside its footprint
      }
      canvas.set(col, row, robot ? kRobot : painted ? kWhite : kCarpet);
    }
  }
  for (int j = 0; j < kFieldLineCount; ++j) {
    if (kFieldLines[j].kind != FeatureKind::wall) continue;
    const sim::FloorSegment s = sim::feature_segment(j);
    canvas.line(px(s.x0), py(s.y0), px(s.x1), py(s.y1), 4.0, kWhite);
  }
  for (const Landmark& l : kLandmarks) {
    const double x = l.x / 65536.0, y = l.y / 65536.0;
    for (int dy = -15; dy <= 15; ++dy) {
      for (int dx = -15; dx <= 15; ++dx) {
        const double r = std::hypot(dx, dy);
        if (r <= 15) canvas.set(static_cast<int>(px(x)) + dx, static_cast<int>(py(y)) + dy,
                                landmark_colour(r <= 8 ? l.top : l.bottom));
      }
    }
  }
  // Particle clouds at `clouds` steps spread over the run, the first and last included.
  const std::size_t n = run.trace.size();
  for (int c = 0; c < clouds && n > 0; ++c) {
    const std::size_t k = clouds == 1 ? n - 1 : (n - 1) * static_cast<std::size_t>(c) / static_cast<std::size_t>(clouds - 1);
    for (const sim::FieldPose& p : run.trace[k].particles) {
      canvas.fill_rect(static_cast<int>(px(p.x_mm)), static_cast<int>(py(p.y_mm)), static_cast<int>(px(p.x_mm)) + 1,
                       static_cast<int>(py(p.y_mm)) + 1, kCloud);
    }
  }
  // Where the head looked, every fourth step: a stroke from the true pose
  // along the optical axis's pan, orange looking down (walls/lines), magenta up (landmarks).
  for (std::size_t k = 0; k < n; k += 4) {
    const sim::ReturnStep& s = run.trace[k];
    const double a = (s.truth.theta_deg + s.head.pan_deg) * sim::kPi / 180.0;
    canvas.line(px(s.truth.x_mm), py(s.truth.y_mm), px(s.truth.x_mm + 250 * std::cos(a)),
                py(s.truth.y_mm + 250 * std::sin(a)), 1.0, s.head.tilt_deg > 0 ? kLookUp : kLookDown);
  }
  std::vector<sim::FieldPose> truth{run.start}, estimate;
  for (const sim::ReturnStep& s : run.trace) {
    truth.push_back(s.truth);
    estimate.push_back(s.estimate);
    for (const sim::SeenLine& l : s.lines) {
      double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      sim::robot_to_field(s.truth, l.ends_robot[0], l.ends_robot[1], &x0, &y0);
      sim::robot_to_field(s.truth, l.ends_robot[2], l.ends_robot[3], &x1, &y1);
      canvas.line(px(x0), py(y0), px(x1), py(y1), 1.0, kObserved);
    }
  }
  path(&canvas, truth, kTruth);
  path(&canvas, estimate, kEstimate);
  if (!run.trace.empty()) {
    marker(&canvas, run.trace.back().truth, kTruth);
    marker(&canvas, run.trace.back().estimate, kEstimate);
  }
  return canvas.write(out, error);
}

}  // namespace eval
}  // namespace turf
