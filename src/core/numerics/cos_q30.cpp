#include "trig_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

q30 cos_q30(Angle a) noexcept { return trig::cos(a); }

}  // namespace turf
