#include "trig_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

q30 sin_q30(Angle a) noexcept { return trig::sin(a); }

}  // namespace turf
