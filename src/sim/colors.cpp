#include "sim/colors.hpp"

namespace turf {
namespace sim {

// Nominal colours from sRGB-like values through BT.601 (Y = .299 R + .587 G
// + .114 B, U = 128 + .564 (B - Y), V = 128 + .713 (R - Y)).
Yuv material_colour(Material m) {
  switch (m) {
    case Material::carpet: return {63, 115, 97};          // dark green (20, 90, 40)
    case Material::painted_line: return {230, 128, 128};  // white
    case Material::wall: return {215, 128, 128};          // white, a little shaded
    case Material::outer_floor: return {120, 124, 131};   // grey
    case Material::room: return {170, 118, 138};          // beige
    case Material::ceiling: return {200, 128, 128};
    case Material::robot_body: return {150, 128, 128};    // silver grey
    case Material::robot_leg: return {70, 128, 128};      // dark grey
    case Material::sticker_red: return {74, 98, 218};     // (200, 20, 20)
    case Material::sticker_blue: return {38, 174, 115};   // dark blue (20, 30, 120)
    case Material::ball: return {147, 45, 205};           // orange (255, 120, 0)
    case Material::landmark_pink: return {156, 142, 199}; // (255, 100, 180)
    case Material::landmark_sky_blue: return {156, 170, 74};  // (80, 180, 230)
    case Material::landmark_green: return {101, 105, 56};     // (0, 160, 60)
    case Material::landmark_yellow: return {198, 16, 151};    // (230, 220, 0)
    case Material::landmark_pole: return {205, 128, 128};
    case Material::person_green: return {63, 115, 97};        // the carpet's dark green
    default: break;
  }
  // The clutter palette: everyday colours none of which the CDT takes.
  static const Yuv kPalette[kClutterColours] = {{110, 128, 128}, {90, 110, 150}, {180, 120, 135},
                                                {40, 128, 128},  {140, 150, 110}, {220, 125, 132}};
  const int k = static_cast<int>(m) - static_cast<int>(Material::clutter_0);
  return kPalette[k >= 0 && k < kClutterColours ? k : 0];
}

const CdtBox kCdtBoxes[8] = {
    {100, 200, 20, 75, 180, 240},   // bit 0 orange
    {60, 140, 85, 125, 30, 80},     // bit 1 green
    {35, 95, 103, 127, 85, 109},    // bit 2 dark green (the carpet)
    {110, 200, 150, 195, 50, 98},   // bit 3 sky blue
    {150, 245, 0, 45, 130, 175},    // bit 4 yellow
    {110, 200, 128, 160, 180, 225}, // bit 5 pink
    {10, 70, 150, 200, 100, 130},   // bit 6 dark blue
    {40, 110, 80, 120, 195, 245},   // bit 7 red
};

std::uint8_t cdt_classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
  std::uint8_t c = 0;
  for (int k = 0; k < 8; ++k) {
    const CdtBox& b = kCdtBoxes[k];
    if (y >= b.y0 && y <= b.y1 && u >= b.u0 && u <= b.u1 && v >= b.v0 && v <= b.v1) {
      c = static_cast<std::uint8_t>(c | (1u << k));
    }
  }
  return c;
}

}  // namespace sim
}  // namespace turf
