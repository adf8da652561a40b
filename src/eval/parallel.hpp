// Independent runs on every core (host only): the campaigns' runs, the
// corpus's frames. Results do not depend on the number of jobs as long as
// run i depends on i alone and writes only its own slot.
#ifndef TURF_EVAL_PARALLEL_HPP
#define TURF_EVAL_PARALLEL_HPP

#include <functional>

namespace turf {
namespace eval {

// The machine's cores (at least 1).
int available_cores();

// Calls run(i) for every i in [0, count) on `jobs` threads (jobs <= 1: in
// this thread, in order) and done(finished) after each, one call at a time.
// Every run is made, whatever the others return.
void run_parallel(int count, int jobs, const std::function<void(int i)>& run,
                  const std::function<void(int finished)>& done = {});

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_PARALLEL_HPP
