#include "eval/fault_experiment.hpp"

#include "eval/parallel.hpp"
#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

std::vector<sim::FaultClass> classes_of(const FaultExperiment& e) {
  if (!e.classes.empty()) return e.classes;
  std::vector<sim::FaultClass> all;
  for (const auto& n : sim::kFaultClassNames) all.push_back(n.value);
  return all;
}

void add_broken(long count, const std::vector<std::string>& first, const std::string& where, FaultRow* row) {
  row->broken += count;
  for (const std::string& b : first) {
    if (row->first_broken.size() < 10) row->first_broken.push_back(where + ": " + b);
  }
}

// The class's return runs: the summary, the fault's windows and the recovery.
bool return_row(const FaultExperiment& e, FaultRow* row, Failure* f) {
  ReturnExperiment re;
  re.options.condition = e.condition;
  re.options.observe = sim::ObserveMode::frames;
  re.options.seed = e.seed;
  re.options.fault = row->fault;
  re.runs = e.runs;
  re.jobs = e.jobs;
  re.progress = [&e, row](const std::string& p) {
    if (e.progress) e.progress(std::string("faults: ") + sim::fault_name(row->fault) + ", " + p);
  };
  std::vector<sim::ReturnRun> runs;
  if (!run_return_experiment(re, &runs, f)) return false;
  row->summary = summarize(runs);
  for (const sim::ReturnRun& r : runs) {
    row->began += r.fault_first_step >= 0;
    row->ended += r.fault_ended;
    if (r.recovery_steps >= 0) {
      ++row->recovered;
      row->recovered_in_time += r.recovery_steps <= kKidnapRecoverySteps;
      row->recovery_steps.add(r.recovery_steps);
    }
    add_broken(r.broken, r.first_broken, "return run " + std::to_string(r.run), row);
  }
  return true;
}

const FaultRow* find_row(const std::vector<FaultRow>& rows, sim::FaultClass c) {
  for (const FaultRow& r : rows) {
    if (r.fault == c) return &r;
  }
  return nullptr;
}

double kidnap_share(const FaultRow& r) { return r.began > 0 ? static_cast<double>(r.recovered_in_time) / r.began : kNaN; }

// mean |e_X| of the row against the fault-free one (NaN without it).
double error_ratio(const std::vector<FaultRow>& rows, const FaultRow& r) {
  const FaultRow* none = find_row(rows, sim::FaultClass::none);
  return none == nullptr ? kNaN : r.summary.abs_e_x.mean() / none->summary.abs_e_x.mean();
}

}  // namespace

bool run_fault_experiment(const FaultExperiment& e, std::vector<FaultRow>* rows, Failure* f) {
  rows->clear();
  for (const sim::FaultClass c : classes_of(e)) {
    FaultRow row;
    row.fault = c;
    if (!return_row(e, &row, f)) return false;
    rows->push_back(row);
  }
  // avoid-lines: one run a class, the classes at once.
  std::vector<std::string> errors(rows->size());
  run_parallel(static_cast<int>(rows->size()), e.jobs, [&](int i) {
    FaultRow& row = (*rows)[static_cast<std::size_t>(i)];
    sim::AvoidOptions ao;
    ao.observe = sim::ObserveMode::frames;
    ao.seed = e.seed;
    ao.minutes = e.minutes;
    ao.fault = row.fault;
    if (!sim::run_avoid_lines(ao, &row.avoid, &errors[static_cast<std::size_t>(i)])) return;
    add_broken(row.avoid.broken, row.avoid.first_broken, "avoid-lines", &row);
  }, [&e](int finished) {
    if (e.progress) e.progress("faults: avoid-lines, " + std::to_string(finished) + " classes done");
  });
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!errors[i].empty()) {
      return fail(f, "run_failed", std::string("avoid-lines, fault ") + sim::fault_name((*rows)[i].fault) + ": " + errors[i]);
    }
  }
  return true;
}

bool fault_goals_met(const std::vector<FaultRow>& rows) {
  for (const FaultRow& r : rows) {
    if (r.broken > 0) return false;
    if (r.fault != sim::FaultClass::none && !(error_ratio(rows, r) <= kFaultErrorRatio)) return false;
    if (r.fault == sim::FaultClass::kidnap && !(kidnap_share(r) >= kKidnapRecoveredShare)) return false;
  }
  return true;
}

Json faults_json(const FaultExperiment& e, const std::vector<FaultRow>& rows) {
  Json list = Json::array();
  for (const FaultRow& r : rows) {
    const ReturnSummary& s = r.summary;
    const int n = s.abs_e_x.n();
    const sim::LineAvoidance& a = r.avoid;
    const int encounters = a.line_encounters + a.wall_encounters, avoided = a.line_avoided + a.wall_avoided;
    list.push_back(Json{
        {"fault", sim::fault_name(r.fault)},
        {"return",
         {{"runs", n},
          {"mean_abs_e_x_mm", num(s.abs_e_x.mean())},
          {"error_ratio", num(error_ratio(rows, r))},
          {"within_50_mm", share(s.within_50, n)},
          {"off_300_mm", n - s.within_300},
          {"mean_t_g_s", num(s.t_g.mean())},
          {"fault_began", r.began},
          {"fault_ended", r.ended},
          {"recovered", r.recovered},
          {"recovered_within_20_steps", share(r.recovered_in_time, r.began)},
          {"recovery_steps_median", num(r.recovery_steps.quantile(0.5))},
          {"recovery_steps_p90", num(r.recovery_steps.quantile(0.9))}}},
        {"avoid_lines",
         {{"minutes", num(e.minutes)},
          {"fault_windows", a.fault_windows},
          {"encounters", encounters},
          {"share_avoided", share(avoided, encounters)},
          {"fault_encounters", a.fault_encounters},
          {"fault_share_avoided", share(a.fault_avoided, a.fault_encounters)}}},
        {"broken", r.broken},
        {"first_broken", r.first_broken}});
  }
  const FaultRow* kidnap = find_row(rows, sim::FaultClass::kidnap);
  return Json{{"task", "faults"},
              {"condition", sim::condition_name(e.condition)},
              {"observe", "frames"},
              {"seed", e.seed},
              {"runs", e.runs},
              {"minutes", num(e.minutes)},
              {"classes", std::move(list)},
              {"goals",
               {{"error_ratio_at_most", kFaultErrorRatio},
                {"kidnap_recovered_within_20_steps", kidnap != nullptr ? num(kidnap_share(*kidnap)) : Json()},
                {"met", fault_goals_met(rows)}}}};
}

std::string faults_table(const std::vector<FaultRow>& rows) {
  Table t({"fault", "return runs", "mean abs e_X [mm]", "x fault-free", "within +-50 mm", "off > 300 mm",
           "mean t_G [s]", "recovered within 20 steps", "recovery steps: median, 90 %", "avoid-lines: avoided",
           "in a fault", "broken promises"});
  for (const FaultRow& r : rows) {
    const ReturnSummary& s = r.summary;
    const int n = s.abs_e_x.n();
    const sim::LineAvoidance& a = r.avoid;
    t.row({sim::fault_name(r.fault), cell(n), fmt(s.abs_e_x.mean(), 0), fmt(error_ratio(rows, r), 2),
           percent(s.within_50, n), cell(n - s.within_300), fmt(s.t_g.mean(), 1),
           percent(r.recovered_in_time, r.began),
           fmt(r.recovery_steps.quantile(0.5), 0) + ", " + fmt(r.recovery_steps.quantile(0.9), 0),
           percent(a.line_avoided + a.wall_avoided, a.line_encounters + a.wall_encounters),
           percent(a.fault_avoided, a.fault_encounters) + " of " + cell(a.fault_encounters), std::to_string(r.broken)});
  }
  return t.markdown();
}

}  // namespace eval
}  // namespace turf
