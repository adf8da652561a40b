#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {

// Knuth's algorithm D with 16-bit digits (Hacker's Delight, 2nd ed., fig. 9-3
// "divlu"): normalise the divisor so its top bit is set, then find the two
// 16-bit quotient digits, each from one 32-bit DIVU by the divisor's top half
// and at most two corrections. libgcc's __udivdi3 is generic 64-bit code, much
// slower on the VR4300's 32-bit ABI.
Status udiv64_32(std::uint64_t num, std::uint32_t den, std::uint32_t* quot,
                 std::uint32_t* rem) noexcept {
  if (quot == nullptr) return Status::invalid_argument;
  if (den == 0) return Status::division_by_zero;
  const auto u1 = static_cast<std::uint32_t>(num >> 32);
  const auto u0 = static_cast<std::uint32_t>(num);
  if (u1 >= den) return Status::overflow;
  if (u1 == 0) {  // a 32-bit division: one DIVU gives both
    *quot = u0 / den;
    if (rem != nullptr) *rem = u0 % den;
    return Status::ok;
  }
  constexpr std::uint32_t kDigit = 1u << 16;
  const int shift = clz32(den);
  const std::uint32_t v = den << shift;
  const std::uint32_t vn1 = v >> 16;
  const std::uint32_t vn0 = v & 0xFFFFu;
  const std::uint32_t un32 = shift == 0 ? u1 : (u1 << shift) | (u0 >> (32 - shift));
  const std::uint32_t un10 = u0 << shift;
  const std::uint32_t un1 = un10 >> 16;
  const std::uint32_t un0 = un10 & 0xFFFFu;

  // First digit; rhat < 2^16 whenever the product test is evaluated.
  std::uint32_t q1 = un32 / vn1;
  std::uint32_t rhat = un32 - q1 * vn1;
  while (q1 >= kDigit || q1 * vn0 > ((rhat << 16) | un1)) {
    --q1;
    rhat += vn1;
    if (rhat >= kDigit) break;
  }
  const std::uint32_t un21 = (un32 << 16) + un1 - q1 * v;  // exact modulo 2^32: < v

  std::uint32_t q0 = un21 / vn1;
  rhat = un21 - q0 * vn1;
  while (q0 >= kDigit || q0 * vn0 > ((rhat << 16) | un0)) {
    --q0;
    rhat += vn1;
    if (rhat >= kDigit) break;
  }
  *quot = (q1 << 16) | q0;
  if (rem != nullptr) *rem = ((un21 << 16) + un0 - q0 * v) >> shift;
  return Status::ok;
}

}  // namespace turf
