// Faults in the loop (docs/reliability.md, "Faults in the loop"; host
// only): every fault class of sim/faults.hpp injected into the `return`
// task (frames mode, `runs` runs a class) and into `avoid-lines` (frames
// mode, `minutes` a class), against the same runs without a fault (class
// none). Its results JSON and table, and the goals read from them.
#ifndef TURF_EVAL_FAULT_EXPERIMENT_HPP
#define TURF_EVAL_FAULT_EXPERIMENT_HPP

#include <functional>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/return_experiment.hpp"
#include "eval/stats.hpp"
#include "sim/avoidance.hpp"
#include "sim/faults.hpp"

namespace turf {
namespace eval {

// The goals (the issue's): a fault that ends before the walk does leaves
// mean |e_X| within kFaultErrorRatio of the fault-free figure; after a
// kidnap the estimate is within sim::kRecoveredMm again within
// kKidnapRecoverySteps steps in kKidnapRecoveredShare of the runs.
constexpr double kFaultErrorRatio = 1.5;
constexpr int kKidnapRecoverySteps = 20;
constexpr double kKidnapRecoveredShare = 0.9;

struct FaultExperiment {
  std::vector<sim::FaultClass> classes;  // empty: every class, none first
  int runs = 100;                        // return runs a class
  double minutes = 30;                   // avoid-lines minutes a class
  std::uint64_t seed = 1;
  int jobs = 1;
  sim::ReturnCondition condition = sim::ReturnCondition::both;
  std::function<void(const std::string& progress)> progress;
};

struct FaultRow {
  sim::FaultClass fault = sim::FaultClass::none;
  ReturnSummary summary;
  int began = 0;         // runs in which the fault began (the run measured)
  int ended = 0;         // ... and its last step was walked before the run was over
  int recovered = 0;     // ... and the estimate came within kRecoveredMm
  int recovered_in_time = 0;  // ... within kKidnapRecoverySteps
  Stat recovery_steps;   // of the recovered
  long broken = 0;       // promises broken (return and avoid-lines), the first few described
  std::vector<std::string> first_broken;
  sim::LineAvoidance avoid;
};

// One row a class, in the order of e.classes. Failures: run_failed (a
// run that could not run: an impossible camera state, a refused filter).
bool run_fault_experiment(const FaultExperiment& e, std::vector<FaultRow>* rows, Failure* f);

// The goals met: no promise broken, the error ratio for every class whose
// fault ended in every run, the kidnap's recovery.
bool fault_goals_met(const std::vector<FaultRow>& rows);

Json faults_json(const FaultExperiment& e, const std::vector<FaultRow>& rows);
std::string faults_table(const std::vector<FaultRow>& rows);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_FAULT_EXPERIMENT_HPP
