#include "turf/status.hpp"

namespace turf {

const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::ok: return "ok";
    case Status::division_by_zero: return "division_by_zero";
    case Status::overflow: return "overflow";
    case Status::domain_error: return "domain_error";
    case Status::invalid_argument: return "invalid_argument";
  }
  return "unknown_status";
}

}  // namespace turf
