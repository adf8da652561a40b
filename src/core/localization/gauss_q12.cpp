// A standard normal deviate by the inverse CDF (localization.hpp;
// random_kernel.hpp says how the 32 bits are read).
#include "random_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

q12 gauss_q12(Rng* rng) noexcept { return rng == nullptr ? 0 : random_kernel::gauss(rng); }

}  // namespace turf
