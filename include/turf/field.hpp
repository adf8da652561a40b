// turf: the field (thesis sec. 4.3, appendix A; spec sec. 1).
//
// Sigma_field: origin at the field centre, x towards goal line 2 (x = 1400),
// y towards touch line 1 (y = 900), angles in (-180, 180] deg. Each straight
// feature is the line  y cos(kappa) - x sin(kappa) = rho.
#ifndef TURF_FIELD_HPP
#define TURF_FIELD_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/frame.hpp"

namespace turf {

enum class FeatureKind : std::uint8_t { wall, line };

struct FieldLine {
  const char* name;
  mm_q16 rho;
  Angle kappa;
  FeatureKind kind;
};

// The eleven features of the thesis's table (j = 1..11 at index j - 1).
// The walls bound x in [-1400, 1400], y in [-900, 900], with the corners cut
// by |x| + |y| = 2000; painted lines are white and 25 mm wide, rho is their
// centre.
constexpr int kFieldLineCount = 11;
extern const FieldLine kFieldLines[kFieldLineCount];
// Those bounds in whole mm (inside_field, and the landmark draws' arc).
constexpr std::int32_t kFieldHalfLengthMm = 1400, kFieldHalfWidthMm = 900, kFieldCornerMm = 2000;
constexpr mm_q16 kPaintedLineWidth = 25 * (1 << kMm16Shift);

// The six landmarks: cylinders of two colours, pink and one of sky blue,
// green or yellow. The thesis gives no coordinates; this project's
// assumption (docs/synthetic_camera.md): beyond the touch lines at x = -1350, 0, 1350,
// y = +-1100; sky blue at x = -1350, green at 0, yellow at 1350; pink on top
// on the y > 0 side, at the bottom on the y < 0 side.
struct Landmark {
  const char* name;
  mm_q16 x, y;
  CdtBit top, bottom;
};
constexpr int kLandmarkCount = 6;
extern const Landmark kLandmarks[kLandmarkCount];

}  // namespace turf

#endif  // TURF_FIELD_HPP
