// turf: status codes returned by every fallible entry point.
#ifndef TURF_STATUS_HPP
#define TURF_STATUS_HPP

#include <cstdint>

namespace turf {

// One enum for the whole library so a caller can log any failure by name.
// Values are stable: new codes are appended, never renumbered.
enum class Status : std::uint8_t {
  ok = 0,
  division_by_zero,  // a divisor was zero
  overflow,          // the exact result does not fit the output format
  domain_error,      // the function is undefined there (e.g. atan2(0, 0))
  invalid_argument,  // an argument is outside its documented range
};

// Stable lower-case name of a status ("ok", "division_by_zero", ...).
// Never returns a null pointer; unknown values give "unknown_status".
const char* status_name(Status status) noexcept;

}  // namespace turf

#endif  // TURF_STATUS_HPP
