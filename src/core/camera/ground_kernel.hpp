// Internal: the field point seen at an image point (thesis eq. 3.5.4-3.5.6)
// in 2^-frac_bits mm, shared by ground_point (mm_q4) and the wall/line
// observation (1/256 mm, for the direction of short segments on the field).
#ifndef TURF_CORE_GROUND_KERNEL_HPP
#define TURF_CORE_GROUND_KERNEL_HPP

#include <cstdint>

#include "turf/camera.hpp"

namespace turf {
namespace ground {

// Image points in 1/65536 px (kFinePixelShift; a point between two
// subpx_q8 points stays on the line through them), field points in
// 2^-frac_bits mm, 4 <= frac_bits <= 8. Statuses and the checks on (x, y):
// as ground_point; overflow also when a coordinate does not fit int32.
constexpr int kFinePixelShift = 16;
Status field_point(const CameraTransform& transform, const CameraModel& camera, std::int32_t x_q16,
                   std::int32_t y_q16, int frac_bits, std::int32_t* gx, std::int32_t* gy) noexcept;

}  // namespace ground
}  // namespace turf

#endif  // TURF_CORE_GROUND_KERNEL_HPP
