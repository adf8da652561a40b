// What the subcommands of `turf simulate` share (simulate_command.cpp,
// simulate_faults.cpp): the options, and the progress line on stderr.
#ifndef TURF_CLI_SIMULATE_OPTIONS_HPP
#define TURF_CLI_SIMULATE_OPTIONS_HPP

#include <cstdint>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "eval/parallel.hpp"
#include "sim/faults.hpp"
#include "sim/observe.hpp"
#include "sim/return_task.hpp"

namespace turf {
namespace cli {

struct SimulateOptions {
  sim::ObserveMode observe = sim::ObserveMode::model;
  std::uint64_t seed = 1;
  bool quiet = false;
  std::string out_dir;
  // return
  sim::ReturnCondition condition = sim::ReturnCondition::lines;
  int runs = 10;
  int jobs = eval::available_cores();
  double line_gate_mm = 0;
  bool kinds_known = true, printed_stop_rule = false;
  ResetRule line_reset = kDefaultFilterParams.line_reset;
  sim::HeadMode head = sim::HeadMode::schedule;
  sim::ReturnStart start = sim::ReturnStart::thesis;
  double seconds = -1;  // return: the longest run (-1: 600 s, 60 s from a uniform start)
  // The filter's landmark noise model and its wall/line sigma_zeta scale
  // (FilterParams); negative: the library's default.
  double landmark_bearing_sd_deg = -1, landmark_distance_sd = -1, line_zeta_sd_scale = -1;
  // avoid-*, soak, faults
  double minutes = -1;  // -1: the task's default
  double window_minutes = 20;  // soak
  std::string pack;            // soak: the frames for the target program
  sim::FaultClass fault = sim::FaultClass::none;  // return, avoid-lines
  // faults: the return runs a class, and their condition
  int fault_runs = 100;
  sim::ReturnCondition fault_condition = sim::ReturnCondition::both;
};

// A progress line on stderr, rewritten in place (nothing with --quiet), and its end.
void progress(const SimulateOptions& o, const std::string& text);
void progress_done(const SimulateOptions& o);

// `turf simulate faults` (simulate_faults.cpp).
void add_faults_subcommand(CLI::App* simulate, const std::shared_ptr<SimulateOptions>& o, int* exit_status);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_SIMULATE_OPTIONS_HPP
