// Internal: the digit-by-digit square root in base 4 (no multiply, no
// divide), shared by isqrt32 and isqrt64. `bit` is the highest power of 4 not
// above n; each step decides one bit of the root.
#ifndef TURF_CORE_ISQRT_KERNEL_HPP
#define TURF_CORE_ISQRT_KERNEL_HPP

namespace turf {
namespace detail {

template <class Unsigned>
constexpr Unsigned isqrt_digits(Unsigned n, Unsigned bit) noexcept {
  Unsigned root = 0;
  while (bit != 0) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

}  // namespace detail
}  // namespace turf

#endif  // TURF_CORE_ISQRT_KERNEL_HPP
