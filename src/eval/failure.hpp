// What went wrong, as the command line reports it ({"status","error"}):
// the host libraries return one instead of printing or exiting.
#ifndef TURF_EVAL_FAILURE_HPP
#define TURF_EVAL_FAILURE_HPP

#include <string>

#include "turf/status.hpp"

namespace turf {
namespace eval {

struct Failure {
  std::string status;  // a Status name, or a host one (cannot_read, cannot_write, bad_side_file, ...)
  std::string error;   // a message for people
  bool usage = false;  // bad usage (the command line's exit status 2)
};

// Sets *f and returns false, so that a reader can `return fail(...)`.
bool fail(Failure* f, const std::string& status, const std::string& error, bool usage = false);
bool fail(Failure* f, Status status, const std::string& error, bool usage = false);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_FAILURE_HPP
