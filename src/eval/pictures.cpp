#include "eval/pictures.hpp"

#include <algorithm>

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

// The frame of a rectangle, `w` canvas pixels wide inside its corners.
void draw_frame(int x0, int y0, int x1, int y1, int w, Rgb c, Canvas* canvas) {
  canvas->fill_rect(x0, y0, x1, y0 + w - 1, c);
  canvas->fill_rect(x0, y1 - w + 1, x1, y1, c);
  canvas->fill_rect(x0, y0, x0 + w - 1, y1, c);
  canvas->fill_rect(x1 - w + 1, y0, x1, y1, c);
}

// A blob's bounding box just outside its pixels: 2 px of its colour between
// 1 px of black on either side.
void draw_box(const BlobReport& b, Canvas* canvas) {
  const int x0 = b.x_min * kScale - 3, y0 = b.y_min * kScale - 3;
  const int x1 = (b.x_max + 1) * kScale + 2, y1 = (b.y_max + 1) * kScale + 2;
  draw_frame(x0 - 1, y0 - 1, x1 + 1, y1 + 1, 4, Rgb{0, 0, 0}, canvas);
  draw_frame(x0, y0, x1, y1, 2, host::cdt_colour(b.colour), canvas);
}

// The sighting's axis T-B (white when usable, black with a red cross at M
// when not) and its name as a flag right of its bands: the top colour over the bottom's.
void draw_sighting(const LandmarkReport& l, const std::vector<BlobReport>& blobs, Canvas* canvas) {
  if (l.landmark < 0 || l.landmark >= kLandmarkCount) return;
  const bool usable = l.status == Status::ok;
  const double mx = at(l.centre[0]), my = at(l.centre[1]);
  canvas->line(at(l.top[0]), at(l.top[1]), at(l.bottom[0]), at(l.bottom[1]), 3.0,
               usable ? Rgb{255, 255, 255} : Rgb{0, 0, 0});
  if (!usable) {
    const double d = 1.5 * kScale;
    canvas->line(mx - d, my - d, mx + d, my + d, 2.0, Rgb{230, 30, 30});
    canvas->line(mx - d, my + d, mx + d, my - d, 2.0, Rgb{230, 30, 30});
  }
  int right = static_cast<int>(l.centre[0]);
  for (const int k : {l.top_blob, l.bottom_blob}) {
    if (k >= 0 && k < static_cast<int>(blobs.size())) right = std::max(right, blobs[k].x_max);
  }
  const int x = (right + 1) * kScale + 6, y = static_cast<int>(my);
  canvas->fill_rect(x - 1, y - 9, x + 8, y + 9, Rgb{0, 0, 0});
  canvas->fill_rect(x, y - 8, x + 7, y - 1, host::cdt_colour(kLandmarks[l.landmark].top));
  canvas->fill_rect(x, y, x + 7, y + 8, host::cdt_colour(kLandmarks[l.landmark].bottom));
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

bool write_landmarks_picture(const std::string& path, const Frame& frame, const LandmarksReport& r,
                             std::string* error) {
  Canvas canvas = host::colour_canvas(frame, kScale);
  for (const BlobReport& b : r.blobs) draw_box(b, &canvas);
  for (const LandmarkReport& l : r.landmarks) draw_sighting(l, r.blobs, &canvas);
  return canvas.write(path, error);
}

}  // namespace eval
}  // namespace turf
