// Accuracy of the core's integer numerics against libm in double, over the
// grids of numerics_grid.hpp. Used by the tests (which assert the bounds) and
// by `turf numerics` (which prints the table of docs/numerics.md).
#ifndef TURF_EVAL_NUMERICS_ACCURACY_HPP
#define TURF_EVAL_NUMERICS_ACCURACY_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace turf {
namespace eval {

struct Accuracy {
  std::string function;    // the core function measured
  std::string unit;        // unit of the errors below
  std::uint64_t points;    // grid points evaluated
  double worst;            // largest |core - reference| seen
  std::string worst_at;    // the input where it was seen
  double promised;         // bound the API documents (numerics.hpp)
  double required;         // bound the foundation issue requires
  std::uint64_t mismatches;  // points where the result is not the reference's
                             // (for exact functions; 0 otherwise)
};

Accuracy sin_accuracy();
Accuracy cos_accuracy();
Accuracy sincos_accuracy();  // also counts results that differ from sin_q30/cos_q30
Accuracy atan2_accuracy();
Accuracy isqrt32_accuracy();
Accuracy isqrt64_accuracy();
Accuracy exp_neg_accuracy();
Accuracy udiv64_32_accuracy();
Accuracy div64_round_accuracy();
Accuracy div_round_accuracy();
Accuracy hough_table_accuracy();

// All of the above, in table order.
std::vector<Accuracy> numerics_accuracy();

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_NUMERICS_ACCURACY_HPP
