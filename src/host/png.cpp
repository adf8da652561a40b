#include "host/png.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace turf {
namespace host {

namespace {

// The C-image's false colours, by priority when several bits are set.
struct BitColour {
  std::uint8_t bit;
  Rgb colour;
};
constexpr BitColour kBitColours[] = {
    {kCdtOrange, {255, 140, 0}},   {kCdtRed, {220, 20, 20}},     {kCdtDarkBlue, {30, 40, 170}},
    {kCdtPink, {255, 110, 190}},   {kCdtYellow, {240, 220, 0}},  {kCdtSkyBlue, {90, 180, 240}},
    {kCdtGreen, {0, 200, 60}},     {kCdtDarkGreen, {0, 100, 0}},
};

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width * height * 3)) {
  fill_rect(0, 0, width - 1, height - 1, background);
}

void Canvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::uint8_t* p = &pixels_[static_cast<std::size_t>((y * width_ + x) * 3)];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x) set(x, y, c);
  }
}

void Canvas::line(double x0, double y0, double x1, double y1, double thickness, Rgb c) {
  // Every pixel whose centre is within thickness / 2 of the segment.
  const double r = thickness / 2, dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const int bx0 = static_cast<int>(std::floor(std::min(x0, x1) - r)), bx1 = static_cast<int>(std::ceil(std::max(x0, x1) + r));
  const int by0 = static_cast<int>(std::floor(std::min(y0, y1) - r)), by1 = static_cast<int>(std::ceil(std::max(y0, y1) + r));
  for (int y = std::max(0, by0); y <= std::min(height_ - 1, by1); ++y) {
    for (int x = std::max(0, bx0); x <= std::min(width_ - 1, bx1); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double t = len2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0, 1.0) : 0.0;
      if (std::hypot(px - x0 - t * dx, py - y0 - t * dy) <= r) set(x, y, c);
    }
  }
}

bool Canvas::write(const std::string& path, std::string* error) const {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    *error = path + ": cannot write";
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    *error = path + ": libpng failed";
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height_; ++y) {
    png_write_row(png, const_cast<png_bytep>(&pixels_[static_cast<std::size_t>(y * width_ * 3)]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    *error = path + ": cannot write";
    return false;
  }
  return true;
}

namespace {

// Each pixel scale x scale in the colour `pixel(row, col)` gives.
template <typename Pixel>
Canvas scaled_canvas(int scale, Pixel pixel) {
  Canvas canvas(kImageWidth * scale, kImageHeight * scale, Rgb{0, 0, 0});
  for (int row = 0; row < kImageHeight; ++row) {
    for (int col = 0; col < kImageWidth; ++col) {
      canvas.fill_rect(col * scale, row * scale, col * scale + scale - 1, row * scale + scale - 1, pixel(row, col));
    }
  }
  return canvas;
}

std::uint8_t clamp_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }

}  // namespace

Canvas luminance_canvas(const Frame& frame, int scale) {
  return scaled_canvas(scale, [&frame](int row, int col) {
    const std::uint8_t v = frame.y[row][col];
    return Rgb{v, v, v};
  });
}

Canvas colour_canvas(const Frame& frame, int scale) {
  return scaled_canvas(scale, [&frame](int row, int col) {
    // The inverse of Y = .299 R + .587 G + .114 B, U = 128 + .564 (B - Y), V = 128 + .713 (R - Y).
    const double y = frame.y[row][col], u = frame.u[row][col] - 128.0, v = frame.v[row][col] - 128.0;
    return Rgb{clamp_byte(y + 1.402 * v), clamp_byte(y - 0.344 * u - 0.714 * v), clamp_byte(y + 1.772 * u)};
  });
}

Rgb cdt_colour(std::uint8_t bit) {
  for (const BitColour& bc : kBitColours) {
    if (bit & bc.bit) return bc.colour;
  }
  return Rgb{0, 0, 0};
}

bool write_frame_png(const std::string& path, const Frame& frame, int scale, std::string* error) {
  const int gap = 2 * scale, half = kImageWidth * scale;
  Canvas canvas(2 * half + gap, kImageHeight * scale, Rgb{255, 255, 255});
  for (int row = 0; row < kImageHeight; ++row) {
    for (int col = 0; col < kImageWidth; ++col) {
      const std::uint8_t v = frame.y[row][col];
      const Rgb cdt = cdt_colour(frame.c[row][col]);
      const int x = col * scale, y = row * scale;
      canvas.fill_rect(x, y, x + scale - 1, y + scale - 1, Rgb{v, v, v});
      canvas.fill_rect(half + gap + x, y, half + gap + x + scale - 1, y + scale - 1, cdt);
    }
  }
  return canvas.write(path, error);
}

}  // namespace host
}  // namespace turf
