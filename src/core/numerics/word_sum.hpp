// Internal: a 64-bit sum kept as its two 32-bit words. On the target (MIPS II,
// 32-bit registers) the compiler's 64-bit add copies its register pair at
// every add; this one is four instructions a term: the low words added, the
// carry out of them, the high words and the carry added. Signed (High =
// int32) or unsigned, the two words are the sum's two's-complement bits, as
// long as the sum and every partial sum fit the 64-bit type (the callers'
// sums are below 2^61).
#ifndef TURF_CORE_WORD_SUM_HPP
#define TURF_CORE_WORD_SUM_HPP

#include <cstdint>

namespace turf {

template <typename High>
struct WordSum {
  std::uint32_t low = 0;
  High high = 0;

  void add(std::uint32_t lo, High hi) noexcept {
    low += lo;
    high = static_cast<High>(high + hi + (low < lo ? 1 : 0));
  }
  void add(std::uint32_t v) noexcept { add(v, 0); }
  // One 32 x 32 multiply (MULT or MULTU) a term.
  void add_product(std::int32_t a, std::int32_t b) noexcept {
    const std::int64_t v = std::int64_t{a} * b;
    add(static_cast<std::uint32_t>(v), static_cast<High>(v >> 32));
  }
  void add_product(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint64_t v = std::uint64_t{a} * b;
    add(static_cast<std::uint32_t>(v), static_cast<High>(v >> 32));
  }
  std::uint64_t bits() const noexcept { return std::uint64_t{static_cast<std::uint32_t>(high)} << 32 | low; }
};

}  // namespace turf

#endif  // TURF_CORE_WORD_SUM_HPP
