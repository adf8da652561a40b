#include "eval/pictures.hpp"

#include "host/png.hpp"

namespace turf {
namespace eval {

using host::Canvas;
using host::Rgb;

namespace {

constexpr int kScale = 4;

// A pixel coordinate on the 4x canvas.
double at(double v) { return (v + 0.5) * kScale; }

void draw_search(const RobotReport& r, Canvas* canvas) {
  for (int i = 0; i < kFootSearches; ++i) {
    if (r.result[i] == SearchResult::outside) continue;
    const Rgb c = r.result[i] == SearchResult::found ? Rgb{60, 200, 60} : Rgb{150, 150, 150};
    canvas->line(at(r.start[i][0]), at(r.start[i][1]), at(r.pixel[i][0]), at(r.pixel[i][1]), 1.0, c);
  }
  const int e = kFootSearches - 1;
  canvas->line(at(r.start[0][0]), at(r.start[0][1]), at(r.start[e][0]), at(r.start[e][1]), 1.5, Rgb{250, 220, 0});
  const Rgb foot = r.found ? Rgb{230, 30, 30} : Rgb{255, 140, 0};
  const int fx = static_cast<int>(at(r.foot_x)), fy = static_cast<int>(at(r.foot_y));
  canvas->fill_rect(fx - kScale / 2 - 1, fy - kScale / 2 - 1, fx + kScale / 2 + 1, fy + kScale / 2 + 1, foot);
}

}  // namespace

bool write_lines_picture(const std::string& path, const Frame& frame, const LinesReport& r, std::string* error) {
  Canvas canvas = host::luminance_canvas(frame, kScale);
  for (const EdgePointReport& p : r.points) {
    const Rgb c = p.polarity == Polarity::left ? Rgb{0, 220, 220} : Rgb{230, 0, 230};
    const int x = static_cast<int>(at(p.x)), y = static_cast<int>(at(p.y));
    canvas.fill_rect(x - 1, y - 1, x, y, c);
  }
  for (const SegmentReport& s : r.segments) {
    const Rgb c = s.kind == LineKind::line ? Rgb{230, 30, 30} : s.kind == LineKind::wall ? Rgb{40, 90, 255}
                                                                                         : Rgb{250, 220, 0};
    canvas.line(at(s.end_px[0]), at(s.end_px[1]), at(s.end_px[2]), at(s.end_px[3]), 2.0, c);
  }
  return canvas.write(path, error);
}

bool write_robots_picture(const std::string& path, const Frame& frame, const RobotsReport& r, std::string* error) {
  Canvas canvas = host::luminance_canvas(frame, kScale);
  for (const RobotReport& robot : r.robots) {
    if (robot.searched) draw_search(robot, &canvas);
    const double cx = at(robot.centre_x), cy = at(robot.centre_y);
    canvas.line(cx - 2 * kScale, cy, cx + 2 * kScale, cy, 1.5, Rgb{255, 255, 255});
    canvas.line(cx, cy - 2 * kScale, cx, cy + 2 * kScale, 1.5, Rgb{255, 255, 255});
  }
  return canvas.write(path, error);
}

}  // namespace eval
}  // namespace turf
