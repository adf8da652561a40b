// Thesis sec. 2.4.2: the 3x3 binary median of the C-image's red, dark-blue
// and dark-green planes. The planes are bits of one byte, so a 32-bit word
// holds 4 pixels x 8 bit lanes and one bitwise operation does them all: the
// count of set bits among each lane's 9 pixels is summed by full adders,
// lane by lane in parallel ("bit-sliced"), and compared with 5.
//
// The three planes are bits 7, 6 and 2 of a byte; shifted down by 2 they are
// bits 5, 4 and 0, free in the same byte. So one word carries two image rows
// (row y in the high bits, row y + 1 in the low ones) and one pass of the
// adders filters both: half the work of a row at a time.
#include <cstdint>

#include "turf/robots.hpp"

namespace turf {

namespace {

constexpr int kWords = kImageWidth / 4;  // 22 words of C bytes a row
static_assert(kImageWidth % 4 == 0, "rows of whole words");
static_assert(kImageHeight % 2 == 0, "rows in pairs");
constexpr int kPairShift = 2;  // the second row's planes: bits 5, 4 and 0
constexpr std::uint32_t kPlanes = 0x01010101u * kRobotPlanesMask;
constexpr std::uint32_t kPairPlanes = kPlanes >> kPairShift;
static_assert((kPlanes & kPairPlanes) == 0, "the shifted planes are free bits of the byte");

// A full adder on 32 lanes: the sum bit and the carry of a + b + c.
constexpr std::uint32_t sum3(std::uint32_t a, std::uint32_t b, std::uint32_t c) noexcept { return a ^ b ^ c; }
constexpr std::uint32_t carry3(std::uint32_t a, std::uint32_t b, std::uint32_t c) noexcept {
  return (a & b) | (c & (a ^ b));
}

// The word of the neighbours to the left (x - 1) and to the right (x + 1) of
// a word's four pixels, from it and the words beside it. Which end of the
// word holds the first pixel depends on the byte order.
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr std::uint32_t left_of(std::uint32_t here, std::uint32_t before) noexcept { return here << 8 | before >> 24; }
constexpr std::uint32_t right_of(std::uint32_t here, std::uint32_t after) noexcept { return here >> 8 | after << 24; }
constexpr std::uint32_t first_pixel_as_before(std::uint32_t w) noexcept { return w << 24; }
constexpr std::uint32_t last_pixel_as_after(std::uint32_t w) noexcept { return w >> 24; }
#else
constexpr std::uint32_t left_of(std::uint32_t here, std::uint32_t before) noexcept { return here >> 8 | before << 24; }
constexpr std::uint32_t right_of(std::uint32_t here, std::uint32_t after) noexcept { return here << 8 | after >> 24; }
constexpr std::uint32_t first_pixel_as_before(std::uint32_t w) noexcept { return w >> 24; }
constexpr std::uint32_t last_pixel_as_after(std::uint32_t w) noexcept { return w << 24; }
#endif

// Four C bytes at a 4-aligned place (Frame and RobotPlanes are, and so are
// their rows: 88 bytes) as one word: one load, one store.
std::uint32_t load(const std::uint8_t* p) noexcept {
  std::uint32_t w = 0;
  __builtin_memcpy(&w, __builtin_assume_aligned(p, 4), sizeof w);
  return w;
}
void store(std::uint8_t* p, std::uint32_t w) noexcept { __builtin_memcpy(__builtin_assume_aligned(p, 4), &w, sizeof w); }

// The column sums of one word of two rows packed together: rows y - 1, y,
// y + 1 in the high planes and y, y + 1, y + 2 in the low ones; `ones` has
// weight 1, `twos` weight 2.
struct ColumnSums {
  std::uint32_t ones, twos;
};
[[gnu::always_inline]] inline ColumnSums column_sums(const std::uint8_t* r0, const std::uint8_t* r1,
                                                    const std::uint8_t* r2, const std::uint8_t* r3,
                                                    int byte) noexcept {
  const std::uint32_t w0 = load(r0 + byte) & kPlanes, w1 = load(r1 + byte) & kPlanes;
  const std::uint32_t w2 = load(r2 + byte) & kPlanes, w3 = load(r3 + byte) & kPlanes;
  const std::uint32_t a = w0 | w1 >> kPairShift, b = w1 | w2 >> kPairShift, c = w2 | w3 >> kPairShift;
  return {sum3(a, b, c), carry3(a, b, c)};
}

// The median of a word's four pixels (both rows) from its column sums and
// those of the words before and after it: (1 + 2 + 2) bits to a count of
// 0..9, then count >= 5.
[[gnu::always_inline]] inline std::uint32_t median_of(ColumnSums before, ColumnSums here, ColumnSums after) noexcept {
  const std::uint32_t ol = left_of(here.ones, before.ones), orr = right_of(here.ones, after.ones);
  const std::uint32_t tl = left_of(here.twos, before.twos), tr = right_of(here.twos, after.twos);
  const std::uint32_t count1 = sum3(ol, here.ones, orr), carry2 = carry3(ol, here.ones, orr);  // weights 1, 2
  const std::uint32_t twos2 = sum3(tl, here.twos, tr), carry4 = carry3(tl, here.twos, tr);     // weights 2, 4
  const std::uint32_t count2 = carry2 ^ twos2, into4 = carry2 & twos2;
  const std::uint32_t count4 = carry4 ^ into4, count8 = carry4 & into4;
  // 5 = 0b0101: 8 or more, or 4 or more with 1 or 2 more.
  return count8 | (count4 & (count2 | count1));
}

}  // namespace

Status median_filter(const Frame& frame, RobotPlanes* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  for (int y = 0; y < kImageHeight; y += 2) {
    // Rows y - 1 .. y + 2; outside the image the border rows repeat.
    const std::uint8_t* const r0 = frame.c[y > 0 ? y - 1 : 0];
    const std::uint8_t* const r1 = frame.c[y];
    const std::uint8_t* const r2 = frame.c[y + 1];
    const std::uint8_t* const r3 = frame.c[y + 2 < kImageHeight ? y + 2 : kImageHeight - 1];
    std::uint8_t* const first = out->c[y];
    std::uint8_t* const second = out->c[y + 1];
    ColumnSums here = column_sums(r0, r1, r2, r3, 0);
    // Left of the first pixel its own column repeats.
    ColumnSums before{first_pixel_as_before(here.ones), first_pixel_as_before(here.twos)};
    for (int w = 1; w < kWords; ++w) {
      const ColumnSums after = column_sums(r0, r1, r2, r3, 4 * w);
      const std::uint32_t median = median_of(before, here, after);
      store(first + 4 * (w - 1), median & kPlanes);
      store(second + 4 * (w - 1), median << kPairShift & kPlanes);
      before = here;
      here = after;
    }
    const ColumnSums after{last_pixel_as_after(here.ones), last_pixel_as_after(here.twos)};
    const std::uint32_t median = median_of(before, here, after);
    store(first + 4 * (kWords - 1), median & kPlanes);
    store(second + 4 * (kWords - 1), median << kPairShift & kPlanes);
  }
  return Status::ok;
}

}  // namespace turf
