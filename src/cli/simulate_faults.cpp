// turf simulate faults: every fault class injected into `return` and
// `avoid-lines` in frames mode, against the fault-free runs
// (docs/reliability.md, "Faults in the loop").
#include "cli/simulate_options.hpp"
#include "eval/fault_experiment.hpp"
#include "host/files.hpp"

namespace turf {
namespace cli {

namespace {

int faults_task(const SimulateOptions& o) {
  eval::FaultExperiment e;
  e.runs = o.fault_runs;
  e.minutes = o.minutes > 0 ? o.minutes : 30;
  e.seed = o.seed;
  e.jobs = o.jobs;
  e.condition = o.fault_condition;
  e.progress = [&o](const std::string& text) { progress(o, text); };
  std::vector<eval::FaultRow> rows;
  eval::Failure f;
  const bool ran = eval::run_fault_experiment(e, &rows, &f);
  progress_done(o);
  if (!ran) return fail(f);
  const Json out = eval::faults_json(e, rows);
  std::string why;
  if (!o.out_dir.empty() &&
      (!host::make_dir(o.out_dir, &why) ||
       !host::write_file(o.out_dir + "/results.json", host::dump_json(out) + "\n", &why) ||
       !host::write_file(o.out_dir + "/table.md", eval::faults_table(rows), &why))) {
    return fail("cannot_write", why);
  }
  const int printed = print_json(out);
  long broken = 0;
  for (const eval::FaultRow& r : rows) broken += r.broken;
  return broken > 0 ? 1 : printed;  // a broken promise fails the run; the goals are reported
}

}  // namespace

void add_faults_subcommand(CLI::App* simulate, const std::shared_ptr<SimulateOptions>& o, int* exit_status) {
  CLI::App* faults = simulate->add_subcommand(
      "faults", wrap("every fault class (corrupted frames, joints off, odometry spikes, dropped frames, a kidnap, "
                     "mixed) injected into return and avoid-lines in frames mode, against the same runs without a "
                     "fault (docs/reliability.md, \"Faults in the loop\"). --observe is ignored. Exit status 1 when a "
                     "core call or the filter broke a promise"));
  add_choice(faults, "--condition", &o->fault_condition, sim::kReturnConditionNames,
             "return: what the filter is given (default both)");
  faults->add_option("--runs", o->fault_runs, "return runs a class (default 100)")->type_name("N")->check(CLI::Range(1, 100000));
  faults->add_option("--minutes", o->minutes, "avoid-lines minutes a class (default 30)")
      ->type_name("M")
      ->check(CLI::Range(0.5, 600.0));
  faults->add_option("--jobs", o->jobs, "runs at once (default: one a core); the results do not depend on it")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  faults->callback([o, exit_status] { *exit_status = faults_task(*o); });
}

}  // namespace cli
}  // namespace turf
