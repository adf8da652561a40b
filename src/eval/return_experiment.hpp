// The thesis's localization task in closed loop (sec. 5.4.2, 6.3: Fig. 5.20,
// Table 6.3) run many times, and its outputs: the results JSON, the table,
// the final positions as CSV, the histogram's gnuplot script
// (docs/experiments.md; host only).
#ifndef TURF_EVAL_RETURN_EXPERIMENT_HPP
#define TURF_EVAL_RETURN_EXPERIMENT_HPP

#include <functional>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/stats.hpp"
#include "sim/return_task.hpp"

namespace turf {
namespace eval {

struct ReturnExperiment {
  sim::ReturnOptions options;  // .trace and .progress are set per run
  int runs = 10;
  int jobs = 1;                // runs at once; the results do not depend on it
  bool trace_first = false;    // keep run 0's steps (the field picture)
  // Called as runs finish (runs > 1), or after every step (one run).
  std::function<void(const std::string& progress)> progress;
};

struct ReturnSummary {
  Stat e_x, abs_e_x, t_g;
  int within_50 = 0, within_300 = 0, confusions = 0, stopped = 0, collisions = 0;
  double worst = 0;
  // Global localization (ReturnStart::uniform): the runs localized at their
  // end, and the median of the steps to it (a run never localized counts as
  // beyond every other; -1 when half the runs or more never were).
  int localized = 0;
  double median_localized_steps = -1;
};
ReturnSummary summarize(const std::vector<sim::ReturnRun>& runs);

// Every run, in order of its number. Failures: run_failed (the first failed run's message).
bool run_return_experiment(const ReturnExperiment& e, std::vector<sim::ReturnRun>* runs, Failure* f);

Json return_json(const ReturnExperiment& e, const std::vector<sim::ReturnRun>& runs, const ReturnSummary& s);
std::string return_table(const ReturnExperiment& e, const std::vector<sim::ReturnRun>& runs, const ReturnSummary& s);
std::string return_csv(const std::vector<sim::ReturnRun>& runs);
// gnuplot: DIR/histogram.png of DIR/final_x.csv.
std::string histogram_script(const std::string& dir, const ReturnExperiment& e);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_RETURN_EXPERIMENT_HPP
