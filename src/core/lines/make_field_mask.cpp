// Thesis sec. 2.3.1 and 2.3.5: the C-image's dark-green plane as bits, once
// a frame, for the edge points' boundary pixels and the wall/line rule.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "turf/lines.hpp"

namespace turf {

namespace {

// The dark-green bits of four C bytes (pixels x .. x+3) as bits 0..3: bit 2
// of each byte moved to bit 0, then the four gathered (their places in the
// word depend on the byte order; the result does not).
constexpr std::uint32_t four_pixels(std::uint32_t c) noexcept {
  static_assert(kCdtDarkGreen == 1u << 2, "dark green is bit 2 of the C byte");
  const std::uint32_t t = (c >> 2) & 0x01010101u;
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  return (t | t >> 7 | t >> 14 | t >> 21) & 0xFu;
#else
  return (t >> 24 | t >> 15 | t >> 6 | t << 3) & 0xFu;
#endif
}

}  // namespace

Status make_field_mask(const Frame& frame, FieldMask* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  static_assert(kImageWidth % 4 == 0, "rows of whole words of C bytes");
  for (int y = 0; y < kImageHeight; ++y) {
    const std::uint8_t* c = frame.c[y];
    std::uint32_t words[kFieldMaskWords] = {0, 0, 0};
#pragma GCC unroll 22
    for (int x = 0; x < kImageWidth; x += 4) {
      std::uint32_t four = 0;
      __builtin_memcpy(&four, c + x, sizeof four);  // one load (lwl/lwr where unaligned)
      words[x >> 5] |= four_pixels(four) << (x & 31);
    }
    int before = 0;
    for (int w = 0; w < kFieldMaskWords; ++w) {
      out->bits[y][w] = words[w];
      out->before[y][w] = static_cast<std::uint8_t>(before);
      before += bits::popcount32(words[w]);
    }
    out->before[y][kFieldMaskWords] = static_cast<std::uint8_t>(before);
  }
  return Status::ok;
}

}  // namespace turf
