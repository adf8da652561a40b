// Pictures for people (host only, through libpng): a frame's luminance and
// C-image side by side, or any RGB canvas the tools draw on.
#ifndef TURF_HOST_PNG_HPP
#define TURF_HOST_PNG_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "turf/frame.hpp"

namespace turf {
namespace host {

struct Rgb {
  std::uint8_t r, g, b;
};

// An RGB picture with the few drawing operations the commands need.
class Canvas {
 public:
  Canvas(int width, int height, Rgb background);
  int width() const { return width_; }
  int height() const { return height_; }
  void set(int x, int y, Rgb c);                             // ignored outside
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);     // inclusive corners, clipped
  void line(double x0, double y0, double x1, double y1, double thickness, Rgb c);
  bool write(const std::string& path, std::string* error) const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

// The luminance (left) and the C-image's false colours (right), each pixel
// scale x scale.
bool write_frame_png(const std::string& path, const Frame& frame, int scale, std::string* error);

// The luminance alone, each pixel scale x scale: the base of overlays.
Canvas luminance_canvas(const Frame& frame, int scale);
// The frame in colour (Y, U, V through BT.601), each pixel scale x scale.
Canvas colour_canvas(const Frame& frame, int scale);

// The false colour of one C bit (as write_frame_png draws it); black for none.
Rgb cdt_colour(std::uint8_t bit);

}  // namespace host
}  // namespace turf

#endif  // TURF_HOST_PNG_HPP
