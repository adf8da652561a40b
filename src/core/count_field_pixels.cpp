// Thesis sec. 2.3.5: the dark-green pixels of each row, as counts left of
// every column, so that the pixels on one side of any line can be counted
// row by row.
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

Status count_field_pixels(const Frame& frame, FieldCensus* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  for (int y = 0; y < kImageHeight; ++y) {
    std::uint8_t* before = out->before[y];
    std::uint32_t n = 0;  // at most 88
    before[0] = 0;
    for (int x = 0; x < kImageWidth; ++x) {
      n += (frame.c[y][x] >> 2) & 1u;
      static_assert(kCdtDarkGreen == 1u << 2, "dark green is bit 2");
      before[x + 1] = static_cast<std::uint8_t>(n);
    }
  }
  return Status::ok;
}

}  // namespace turf
