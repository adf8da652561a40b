// The one random number generator of the host side: splitmix64, with
// uniform and normal (Box-Muller) draws. Fixed arithmetic, so the same seed
// gives the same numbers on every run and every machine with the same libm.
#ifndef TURF_SIM_RANDOM_HPP
#define TURF_SIM_RANDOM_HPP

#include <cmath>
#include <cstdint>

namespace turf {
namespace sim {

struct Random {
  std::uint64_t state;

  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
  double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
};

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_RANDOM_HPP
