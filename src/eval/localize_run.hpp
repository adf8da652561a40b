// `turf localize`: Sensor Resetting Localization over a log of steps, one
// JSON line in and one out (docs/localization.md, "Command line"; host only).
#ifndef TURF_EVAL_LOCALIZE_RUN_HPP
#define TURF_EVAL_LOCALIZE_RUN_HPP

#include <memory>
#include <string>

#include "eval/failure.hpp"
#include "eval/localize_log.hpp"

namespace turf {
namespace eval {

struct LocalizeOptions {
  std::uint32_t seed = 1;
  FilterParams params = kDefaultFilterParams;
  std::string particles_dir;  // DIR/step_NNNN.csv after each step (and step 0, the start); "": none
};

class LocalizeRun {
 public:
  explicit LocalizeRun(LocalizeOptions options);
  ~LocalizeRun();
  // One line of the log: *out is the line to print ("" for a blank line).
  // A malformed line gives {"line","status","error"} and no step; false only
  // when the run cannot go on (the filter refused to start, a file cannot be
  // written: *f says why). *malformed tells a reported line.
  bool line(int number, const std::string& text, std::string* out, bool* malformed, Failure* f);
  // At the end of the log: starts the filter if no line did (its particles of step 0).
  bool finish(Failure* f);

 private:
  bool start(const Init* init, Failure* f);
  bool step(const Odometry& odometry, const StepReadings& readings, std::string* out, Problem* p, Failure* f);

  LocalizeOptions options_;
  std::unique_ptr<ParticleFilter> filter_;
  std::unique_ptr<FilterWorkspace> workspace_;
  bool started_ = false;
  int steps_ = 0;
};

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LOCALIZE_RUN_HPP
