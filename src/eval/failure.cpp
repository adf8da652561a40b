#include "eval/failure.hpp"

namespace turf {
namespace eval {

bool fail(Failure* f, const std::string& status, const std::string& error, bool usage) {
  *f = Failure{status, error, usage};
  return false;
}

bool fail(Failure* f, Status status, const std::string& error, bool usage) {
  return fail(f, status_name(status), error, usage);
}

}  // namespace eval
}  // namespace turf
