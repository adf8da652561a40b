// Predict's gait noise for one particle: three coarse deviates from one
// generator output (localization.hpp; random_kernel.hpp says how the 32 bits
// are read).
#include "random_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

StepNoise step_noise(Rng* rng) noexcept { return rng == nullptr ? StepNoise{0, 0, 0} : random_kernel::step_noise(rng); }

}  // namespace turf
