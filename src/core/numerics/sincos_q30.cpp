#include "trig_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

SinCos sincos_q30(Angle a) noexcept { return trig::sincos(a); }

}  // namespace turf
