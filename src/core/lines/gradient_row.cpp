// The windowed Hough's gradient row (lines.hpp; docs/lines.md, "The windowed
// Hough"), checked.
#include <cstdint>

#include "hough_kernel.hpp"
#include "turf/lines.hpp"

namespace turf {

Status gradient_row(std::int32_t gx, std::int32_t gy, std::int32_t* row) noexcept {
  const bool in_range = gx >= -kSobelMax && gx <= kSobelMax && gy >= -kSobelMax && gy <= kSobelMax;
  if (row == nullptr || !in_range || (gx == 0 && gy == 0)) return Status::invalid_argument;
  *row = hough_kernel::nearest_row(gx, gy);
  return Status::ok;
}

}  // namespace turf
