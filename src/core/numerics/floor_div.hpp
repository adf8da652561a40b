// Internal: floor division of int32 (C++ division truncates toward zero), for
// the wall/line rules' exact image geometry (classify_segment, classify_band).
#ifndef TURF_CORE_FLOOR_DIV_HPP
#define TURF_CORE_FLOOR_DIV_HPP

#include <cstdint>

namespace turf {

// floor(a / b) for b != 0.
constexpr std::int32_t floor_div(std::int32_t a, std::int32_t b) noexcept {
  const std::int32_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

}  // namespace turf

#endif  // TURF_CORE_FLOOR_DIV_HPP
