#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {

Status div64_round(std::int64_t num, std::int32_t den, std::int32_t* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  if (den == 0) return Status::division_by_zero;
  const std::uint64_t n = num < 0 ? 0u - static_cast<std::uint64_t>(num) : static_cast<std::uint64_t>(num);
  const std::uint32_t d = abs_u32(den);
  std::uint32_t q = 0;
  std::uint32_t r = 0;
  const Status s = udiv64_32(n, d, &q, &r);
  if (s != Status::ok) return s;
  // floor(v + 1/2) of v = +-(q + r/d): a positive value rounds up from the
  // half (2r >= d), a negative one only beyond it (2r > d).
  const bool negative = (num < 0) != (den < 0);
  const bool up = negative ? r > d - r : r >= d - r;
  const std::uint32_t limit = negative ? 0x80000000u : 0x7FFFFFFFu;
  if (q > limit - (up ? 1u : 0u)) return Status::overflow;
  if (up) ++q;
  // -q for q in [1, 2^31] written without a signed overflow.
  *out = !negative || q == 0 ? static_cast<std::int32_t>(q) : -static_cast<std::int32_t>(q - 1u) - 1;
  return Status::ok;
}

}  // namespace turf
