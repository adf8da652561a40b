#include "eval/return_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "eval/parallel.hpp"
#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

std::string label(const ReturnExperiment& e) {
  return std::string("return ") + sim::condition_name(e.options.condition) + " (" +
         sim::observe_name(e.options.observe) + ")";
}

Json run_json(const sim::ReturnRun& r, bool fault) {
  Json j{{"run", r.run},
              {"final_x_mm", num(r.final_x_mm)},
              {"final_y_mm", num(r.final_y_mm)},
              {"e_x_mm", num(r.e_x_mm)},
              {"t_g_s", r.stopped ? num(r.t_g_s) : Json()},
              {"stopped", r.stopped},
              {"resets", r.resets},
              {"confused", r.confused},
              {"collisions", r.collisions},
              {"wall_contacts", r.wall_contacts},
              {"steps", r.steps}};
  if (fault) {
    j["fault_steps"] = Json::array({r.fault_first_step, r.fault_end_step});
    j["fault_ended"] = r.fault_ended;
    j["recovery_steps"] = r.recovery_steps >= 0 ? Json(r.recovery_steps) : Json();
  }
  if (r.broken > 0) j["broken"] = Json{{"count", r.broken}, {"first", r.first_broken}};
  return j;
}

}  // namespace

ReturnSummary summarize(const std::vector<sim::ReturnRun>& runs) {
  ReturnSummary s;
  for (const sim::ReturnRun& r : runs) {
    s.e_x.add(r.e_x_mm);
    s.abs_e_x.add(std::fabs(r.e_x_mm));
    if (r.stopped) s.t_g.add(r.t_g_s), ++s.stopped;
    s.within_50 += std::fabs(r.e_x_mm) <= 50;
    s.within_300 += std::fabs(r.e_x_mm) <= 300;
    s.confusions += r.confused;
    s.collisions += r.collisions > 0;
    s.worst = std::max(s.worst, std::fabs(r.e_x_mm));
    s.localized += r.localized_steps >= 0;
  }
  std::vector<double> steps;
  for (const sim::ReturnRun& r : runs) steps.push_back(r.localized_steps >= 0 ? r.localized_steps : 1e300);
  std::sort(steps.begin(), steps.end());
  if (!steps.empty()) {
    const double m = steps[(steps.size() - 1) / 2];  // the lower median: an observed value
    s.median_localized_steps = m < 1e300 ? m : -1;
  }
  return s;
}

bool run_return_experiment(const ReturnExperiment& e, std::vector<sim::ReturnRun>* runs, Failure* f) {
  const std::size_t n = static_cast<std::size_t>(e.runs);
  runs->assign(n, sim::ReturnRun{});
  std::vector<std::string> errors(n);
  const auto one = [&](int r) {
    sim::ReturnOptions ro = e.options;
    ro.trace = r == 0 && e.trace_first;
    if (e.runs == 1 && e.progress) {
      ro.progress = [&e](int step, double t) {
        e.progress(label(e) + ": step " + std::to_string(step) + ", t = " + fmt(t, 1) + " s");
      };
    }
    const std::size_t i = static_cast<std::size_t>(r);
    if (!sim::run_return(ro, r, &(*runs)[i], &errors[i]) && errors[i].empty()) errors[i] = "failed";
  };
  const auto done = [&e](int finished) {
    if (e.runs > 1 && e.progress) e.progress(label(e) + ": run " + std::to_string(finished) + "/" + std::to_string(e.runs));
  };
  run_parallel(e.runs, e.jobs, one, done);
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i].empty()) return fail(f, "run_failed", "run " + std::to_string(i) + ": " + errors[i]);
  }
  return true;
}

Json return_json(const ReturnExperiment& e, const std::vector<sim::ReturnRun>& runs, const ReturnSummary& s) {
  Json list = Json::array();
  const bool fault = e.options.fault != sim::FaultClass::none;
  for (const sim::ReturnRun& r : runs) list.push_back(run_json(r, fault));
  const int n = static_cast<int>(runs.size());
  const sim::ReturnOptions& o = e.options;
  Json out{{"task", "return"},
              {"condition", sim::condition_name(o.condition)},
              {"observe", sim::observe_name(o.observe)},
              {"landmarks", o.observe == sim::ObserveMode::frames ? "from the frame" : "modelled"},
              {"seed", o.seed},
              {"kinds", o.model_kinds_known ? "known" : "unknown"},
              {"line_reset", enum_name(o.filter.line_reset)},
              {"head", sim::head_mode_name(o.head)},
              {"start", sim::start_name(o.start)},
              {"line_gate_mm", num(o.line_gate_mm)},
              {"stop_rule", o.stop_max_sd_mm > 0 ? "guarded" : "printed"},
              {"landmark_bearing_sd_deg", num(o.filter.landmark_bearing_sd_deg_q16 / 65536.0)},
              {"landmark_distance_sd", num(o.filter.landmark_distance_sd / 65536.0)},
              {"line_zeta_sd_scale", num(o.filter.line_zeta_sd_scale / 65536.0)},
              {"runs", std::move(list)},
              {"summary",
               {{"runs", n},
                {"stopped", s.stopped},
                {"mean_e_x_mm", num(s.e_x.mean())},
                {"sd_e_x_mm", num(s.e_x.sd())},
                {"mean_abs_e_x_mm", num(s.abs_e_x.mean())},
                {"within_50_mm", num(static_cast<double>(s.within_50) / n)},
                {"within_300_mm", num(static_cast<double>(s.within_300) / n)},
                {"worst_abs_e_x_mm", num(s.worst)},
                {"mean_t_g_s", num(s.t_g.mean())},
                {"confusions", s.confusions},
                {"runs_with_collisions", s.collisions}}}};
  if (fault) out["fault"] = sim::fault_name(o.fault);
  if (o.start == sim::ReturnStart::uniform) {
    out["summary"]["localized"] = num(static_cast<double>(s.localized) / n);
    out["summary"]["median_steps_to_localized"] = num(s.median_localized_steps);
  }
  return out;
}

std::string return_table(const ReturnExperiment& e, const std::vector<sim::ReturnRun>& runs, const ReturnSummary& s) {
  Table t({"run", "e_X [mm]", "t_G [s]"});
  for (const sim::ReturnRun& r : runs) t.row({cell(r.run), fmt(r.e_x_mm, 0), r.stopped ? fmt(r.t_g_s, 1) : "-"});
  t.row({"mean", fmt(s.e_x.mean(), 0), fmt(s.t_g.mean(), 1)});
  const int n = static_cast<int>(runs.size());
  return t.markdown() + "\ncondition " + sim::condition_name(e.options.condition) + ", observe " +
         sim::observe_name(e.options.observe) + ", " + cell(n) + (n == 1 ? " run" : " runs") + ": mean |e_X| " +
         fmt(s.abs_e_x.mean(), 0) + " mm, sd e_X " + fmt(s.e_x.sd(), 0) + " mm, within +-50 mm " +
         percent(s.within_50, n) + ", worst |e_X| " + fmt(s.worst, 0) + " mm, line confusions " +
         cell(s.confusions) + "\n";
}

std::string return_csv(const std::vector<sim::ReturnRun>& runs) {
  Table t({"run", "final_x_mm", "final_y_mm", "e_x_mm", "t_g_s", "stopped", "resets", "confused"});
  for (const sim::ReturnRun& r : runs) {
    t.row({cell(r.run), fmt(r.final_x_mm, 1), fmt(r.final_y_mm, 1), fmt(r.e_x_mm, 1),
           r.stopped ? fmt(r.t_g_s, 1) : "-", flag(r.stopped), cell(r.resets), flag(r.confused)});
  }
  return t.csv();
}

std::string histogram_script(const std::string& dir, const ReturnExperiment& e) {
  return "set datafile separator ','\n"
         "set terminal pngcairo size 800,480 font 'DejaVu Sans,11' noenhanced\n"
         "set output '" + dir + "/histogram.png'\n"
         "set title 'final x: return, " + sim::condition_name(e.options.condition) + ", " +
         sim::observe_name(e.options.observe) + " (cf. thesis Fig. 5.20)'\n"
         "set xlabel 'final x [mm] (goal 950)'\nset ylabel 'runs'\nset grid\nset boxwidth 45\n"
         "set style fill solid 0.6\nset xrange [-200:1500]\nset yrange [0:*]\n"
         "set arrow from 900,graph 0 to 900,graph 1 nohead dt 2\nset arrow from 1000,graph 0 to 1000,graph 1 nohead dt 2\n"
         "bin(x) = 50 * floor((x + 25) / 50)\n"
         "plot '" + dir + "/final_x.csv' skip 1 using (bin($2)):(1) smooth frequency with boxes lc rgb '#1f77b4' notitle\n";
}

}  // namespace eval
}  // namespace turf
