#include "cli/png_writer.hpp"

#include <png.h>

#include <cstdio>
#include <vector>

namespace turf {
namespace cli {

namespace {

// The C-image's false colours, by priority when several bits are set.
struct BitColour {
  std::uint8_t bit, r, g, b;
};
constexpr BitColour kBitColours[] = {
    {kCdtOrange, 255, 140, 0},   {kCdtRed, 220, 20, 20},     {kCdtDarkBlue, 30, 40, 170},
    {kCdtPink, 255, 110, 190},   {kCdtYellow, 240, 220, 0},  {kCdtSkyBlue, 90, 180, 240},
    {kCdtGreen, 0, 200, 60},     {kCdtDarkGreen, 0, 100, 0},
};

}  // namespace

bool write_frame_png(const std::string& path, const Frame& frame, int scale, std::string* error) {
  const int gap = 2 * scale;
  const int width = 2 * kImageWidth * scale + gap, height = kImageHeight * scale;
  std::vector<png_byte> pixels(static_cast<std::size_t>(width * height * 3), 255);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < kImageWidth * scale; ++x) {
      const int row = y / scale, col = x / scale;
      png_byte* grey = &pixels[static_cast<std::size_t>((y * width + x) * 3)];
      grey[0] = grey[1] = grey[2] = frame.y[row][col];
      png_byte* cdt = &pixels[static_cast<std::size_t>((y * width + x + kImageWidth * scale + gap) * 3)];
      cdt[0] = cdt[1] = cdt[2] = 0;
      for (const BitColour& bc : kBitColours) {
        if (frame.c[row][col] & bc.bit) {
          cdt[0] = bc.r;
          cdt[1] = bc.g;
          cdt[2] = bc.b;
          break;
        }
      }
    }
  }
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
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, &pixels[static_cast<std::size_t>(y * width * 3)]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

}  // namespace cli
}  // namespace turf
