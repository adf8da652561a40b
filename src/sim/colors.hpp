// Colours of the synthetic world and the colour-detection hardware (CDT)
// model (host only). YUV with 256 levels, U and V centred on 128.
#ifndef TURF_SIM_COLORS_HPP
#define TURF_SIM_COLORS_HPP

#include <cstdint>

#include "sim/world.hpp"

namespace turf {
namespace sim {

struct Yuv {
  double y, u, v;
};

// The colour of a material (docs/synthetic_camera.md lists them).
Yuv material_colour(Material m);

// The CDT as a box of YUV thresholds per colour: the C byte has bit k set
// when (Y, U, V) lies in colour k's box (spec sec. 0: bit0 orange ... bit7 red).
struct CdtBox {
  std::uint8_t y0, y1, u0, u1, v0, v1;
};
extern const CdtBox kCdtBoxes[8];
std::uint8_t cdt_classify(std::uint8_t y, std::uint8_t u, std::uint8_t v);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_COLORS_HPP
