// The particle filter's one source of randomness (localization.hpp):
// xoshiro128++ 1.0 (D. Blackman, S. Vigna, 2019, public domain), seeded by
// splitmix32 (the MurmurHash3 finalizer on a Weyl sequence), so that every
// seed, 0 included, gives a state that is not all zero.
#include <cstdint>

#include "random_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

namespace {

std::uint32_t splitmix32(std::uint32_t* x) noexcept {
  std::uint32_t z = (*x += 0x9E3779B9u);
  z = (z ^ (z >> 16)) * 0x85EBCA6Bu;
  z = (z ^ (z >> 13)) * 0xC2B2AE35u;
  return z ^ (z >> 16);
}

}  // namespace

void rng_seed(std::uint32_t seed, Rng* rng) noexcept {
  if (rng == nullptr) return;
  std::uint32_t x = seed;
  for (std::uint32_t& w : rng->s) w = splitmix32(&x);
  if ((rng->s[0] | rng->s[1] | rng->s[2] | rng->s[3]) == 0) rng->s[0] = 1;  // never all zero
}

std::uint32_t rng_next(Rng* rng) noexcept { return rng == nullptr ? 0 : random_kernel::next(rng); }

std::uint32_t rng_below(Rng* rng, std::uint32_t n) noexcept {
  // The high word of output * n: one MULTU, no division; bias < n / 2^32.
  return static_cast<std::uint32_t>((std::uint64_t{rng_next(rng)} * n) >> 32);
}

}  // namespace turf
