// turf simulate return|avoid-lines|avoid-robots [--condition C] [--runs N] [--seed S]
//               [--observe model|frames] [--line-gate MM] [--minutes M] [--quiet] [-o DIR]
// The thesis's task experiments in closed loop (sec. 5.4, 6.2, 6.3) through
// the whole of turf; docs/experiments.md describes every output and assumption.
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/experiment.hpp"
#include "cli/field_picture.hpp"
#include "sim/avoidance.hpp"
#include "sim/json.hpp"
#include "sim/return_task.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf simulate return|avoid-lines|avoid-robots [--condition C] [--runs N] [--seed S] "
    "[--observe model|frames] [--kinds known|unknown] [--line-reset never|lenser|thesis] [--line-gate MM] "
    "[--stop-rule guarded|printed] [--minutes M] [--quiet] [-o DIR]";

constexpr const char* kHelp = R"(turf simulate: the thesis's task experiments in closed loop, through the
whole of turf (the walker, its camera, the wall/line and robot steps, SRL).

usage: turf simulate TASK [options]

Tasks:
  return        walk back from (-950, 0, 90) to one's own penalty line x = 950,
                avoiding the robot standing at (0, 0, 90) (sec. 5.4.2, 6.3:
                Fig. 5.20, Table 6.3). Conditions: dead-reckoning, landmarks,
                lines, both (default lines).
  avoid-lines   walk between the halfway and the penalty line, stopping and
                turning when a wall/line is within 200 mm (sec. 6.2.1, Table 6.1).
  avoid-robots  a stop-type and a side-step-type robot walking in one half
                (L_f = 500, L_s = 300 mm; sec. 6.2.2, Table 6.2).

Options:
  --condition C        see above
  --runs N             runs (return; default 10, the thesis's), 1 .. 100000
  --seed S             0 .. 2^53 (default 1); the same seed gives the same bytes
  --observe model|frames
                       model: the thesis's simulator's readings from the true pose
                       with the noise of eq. 4.3.12-4.3.13 (default); frames: a frame
                       rendered at the true pose, through the core's wall/line and
                       robot steps (landmarks stay modelled: no detector exists)
  --kinds known|unknown
                       return, model: a reading says "line" (default), or "unknown" as
                       the thesis's simulator had it (sec. 5.4.2)
  --line-reset never|lenser|thesis
                       return: the reset after a wall/line reading: none (default: a
                       reading no sample explains is dropped), Lenser's, or the thesis's
                       (all samples when every weight is 0); landmarks keep Lenser's
  --line-gate MM       return: weigh walls/lines only while the estimate's sd x is below
                       MM (the thesis's remedy for line confusion, sec. 6.3 b); default 0:
                       always
  --stop-rule guarded|printed
                       return: stop when mean x + sd x > 870 and sd x <= 300 mm (default),
                       or the rule as printed (mean x + sd x > 870 alone)
  --minutes M          avoid-*: simulated minutes (default 30 for lines, 20 for robots)
  --quiet              no progress line on stderr
  -o DIR               write DIR/results.json and the task's tables, CSV and pictures
                       (return: table.md, final_x.csv, field.png of run 0, and with more
                       than one run histogram.png, by gnuplot; avoid-*: table.md)

Prints the results JSON (docs/experiments.md) on stdout. Exit status 0; 1 when
a run fails or a file cannot be written; 2 for bad usage.
)";

using sim::Json;

struct Options {
  std::string task, condition, out_dir;
  int runs = 10;
  std::uint64_t seed = 1;
  sim::ObserveMode observe = sim::ObserveMode::model;
  double line_gate_mm = 0, minutes = -1;
  bool quiet = false;
  bool kinds_known = true, printed_stop_rule = false;
  ResetRule line_reset = ResetRule::never;
  bool return_only = false;  // a return-only option (or --runs) was given
};

bool parse_int(const char* text, double lo, double hi, double* out) {
  return parse_number(text, out) && *out == std::floor(*out) && *out >= lo && *out <= hi;
}

const char* observe_name(sim::ObserveMode m) { return m == sim::ObserveMode::model ? "model" : "frames"; }

// A progress line on stderr, rewritten in place.
void progress(const Options& o, const std::string& text) {
  if (!o.quiet) std::fprintf(stderr, "\r%-78s", text.c_str());
}
void progress_done(const Options& o) {
  if (!o.quiet) std::fprintf(stderr, "\n");
}

bool make_dir(const std::string& dir, std::string* why) {
  if (dir.empty()) return true;
  if (mkdir(dir.c_str(), 0777) == 0 || errno == EEXIST) return true;
  *why = "cannot create " + dir;
  return false;
}

// Runs gnuplot on a script; false (with a message) when it is missing or fails.
bool gnuplot(const std::string& script, std::string* why) {
  std::FILE* p = popen("gnuplot >/dev/null 2>&1", "w");  // its messages would mix with the JSON
  if (p == nullptr) {
    *why = "cannot run gnuplot";
    return false;
  }
  std::fputs(script.c_str(), p);
  if (pclose(p) != 0) {
    *why = "gnuplot failed (is it installed? toolchain/setup plots)";
    return false;
  }
  return true;
}

// ------------------------------------------------------------------ return

struct Summary {
  Stat e_x, abs_e_x, t_g;
  int within_50 = 0, within_300 = 0, confusions = 0, stopped = 0, collisions = 0;
  double worst = 0;
};

Summary summarize(const std::vector<sim::ReturnRun>& runs) {
  Summary s;
  for (const sim::ReturnRun& r : runs) {
    s.e_x.add(r.e_x_mm);
    s.abs_e_x.add(std::fabs(r.e_x_mm));
    if (r.stopped) s.t_g.add(r.t_g_s), ++s.stopped;
    s.within_50 += std::fabs(r.e_x_mm) <= 50;
    s.within_300 += std::fabs(r.e_x_mm) <= 300;
    s.confusions += r.confused;
    s.collisions += r.collisions > 0;
    s.worst = std::max(s.worst, std::fabs(r.e_x_mm));
  }
  return s;
}

std::string return_table(const Options& o, const std::vector<sim::ReturnRun>& runs, const Summary& s) {
  std::string md = "| run | e_X [mm] | t_G [s] |\n|---|---|---|\n";
  for (const sim::ReturnRun& r : runs) {
    md += "| " + std::to_string(r.run) + " | " + fmt(r.e_x_mm, 0) + " | " + (r.stopped ? fmt(r.t_g_s, 1) : "-") +
          " |\n";
  }
  md += "| mean | " + fmt(s.e_x.mean(), 0) + " | " + fmt(s.t_g.mean(), 1) + " |\n\n";
  md += "condition " + o.condition + ", observe " + observe_name(o.observe) + ", " + std::to_string(runs.size()) +
        (runs.size() == 1 ? " run" : " runs") + ": mean |e_X| " + fmt(s.abs_e_x.mean(), 0) + " mm, sd e_X " + fmt(s.e_x.sd(), 0) +
        " mm, within +-50 mm " + percent(s.within_50, static_cast<int>(runs.size())) + ", worst |e_X| " +
        fmt(s.worst, 0) + " mm, line confusions " + std::to_string(s.confusions) + "\n";
  return md;
}

std::string histogram_script(const std::string& dir, const Options& o) {
  return "set datafile separator ','\n"
         "set terminal pngcairo size 800,480 font 'DejaVu Sans,11' noenhanced\n"
         "set output '" + dir + "/histogram.png'\n"
         "set title 'final x: return, " + o.condition + ", " + observe_name(o.observe) + " (cf. thesis Fig. 5.20)'\n"
         "set xlabel 'final x [mm] (goal 950)'\nset ylabel 'runs'\nset grid\nset boxwidth 45\n"
         "set style fill solid 0.6\nset xrange [-200:1500]\nset yrange [0:*]\n"
         "set arrow from 900,graph 0 to 900,graph 1 nohead dt 2\nset arrow from 1000,graph 0 to 1000,graph 1 nohead dt 2\n"
         "bin(x) = 50 * floor((x + 25) / 50)\n"
         "plot '" + dir + "/final_x.csv' skip 1 using (bin($2)):(1) smooth frequency with boxes lc rgb '#1f77b4' notitle\n";
}

int return_task(const Options& o) {
  sim::ReturnOptions ro;
  if (!sim::parse_condition(o.condition, &ro.condition)) {
    return fail(Status::invalid_argument, "return: --condition must be dead-reckoning, landmarks, lines or both", true);
  }
  ro.observe = o.observe;
  ro.seed = o.seed;
  ro.line_gate_mm = o.line_gate_mm;
  ro.model_kinds_known = o.kinds_known;
  ro.filter.line_reset = o.line_reset;
  if (o.printed_stop_rule) ro.stop_max_sd_mm = 0;
  std::vector<sim::ReturnRun> runs;
  std::string why;
  for (int r = 0; r < o.runs; ++r) {
    ro.trace = r == 0 && !o.out_dir.empty();
    if (o.runs == 1) {
      ro.progress = [&o](int step, double t) {
        progress(o, "return " + o.condition + " (" + observe_name(o.observe) + "): step " + std::to_string(step) +
                        ", t = " + fmt(t, 1) + " s");
      };
    } else {
      progress(o, "return " + o.condition + " (" + observe_name(o.observe) + "): run " + std::to_string(r + 1) + "/" +
                      std::to_string(o.runs));
    }
    sim::ReturnRun run;
    if (!sim::run_return(ro, r, &run, &why)) {
      progress_done(o);
      return fail("run_failed", "run " + std::to_string(r) + ": " + why);
    }
    runs.push_back(std::move(run));
  }
  progress_done(o);
  const Summary s = summarize(runs);

  Json list = Json::array();
  for (const sim::ReturnRun& r : runs) {
    list.push(Json::object()
                  .set("run", Json::number(r.run))
                  .set("final_x_mm", num(r.final_x_mm))
                  .set("final_y_mm", num(r.final_y_mm))
                  .set("e_x_mm", num(r.e_x_mm))
                  .set("t_g_s", r.stopped ? num(r.t_g_s) : Json())
                  .set("stopped", Json::boolean(r.stopped))
                  .set("resets", Json::number(r.resets))
                  .set("confused", Json::boolean(r.confused))
                  .set("collisions", Json::number(r.collisions))
                  .set("wall_contacts", Json::number(r.wall_contacts))
                  .set("steps", Json::number(r.steps)));
  }
  const double n = static_cast<double>(runs.size());
  Json out = Json::object();
  out.set("task", Json::string("return"))
      .set("condition", Json::string(o.condition))
      .set("observe", Json::string(observe_name(o.observe)))
      .set("landmarks", Json::string("modelled"))
      .set("seed", Json::number(static_cast<double>(o.seed)))
      .set("kinds", Json::string(o.kinds_known ? "known" : "unknown"))
      .set("line_reset", Json::string(o.line_reset == ResetRule::never ? "never" : o.line_reset == ResetRule::lenser ? "lenser" : "thesis"))
      .set("line_gate_mm", num(o.line_gate_mm))
      .set("stop_rule", Json::string(o.printed_stop_rule ? "printed" : "guarded"))
      .set("runs", std::move(list))
      .set("summary", Json::object()
                          .set("runs", Json::number(n))
                          .set("stopped", Json::number(s.stopped))
                          .set("mean_e_x_mm", num(s.e_x.mean()))
                          .set("sd_e_x_mm", num(s.e_x.sd()))
                          .set("mean_abs_e_x_mm", num(s.abs_e_x.mean()))
                          .set("within_50_mm", num(s.within_50 / n))
                          .set("within_300_mm", num(s.within_300 / n))
                          .set("worst_abs_e_x_mm", num(s.worst))
                          .set("mean_t_g_s", num(s.t_g.mean()))
                          .set("confusions", Json::number(s.confusions))
                          .set("runs_with_collisions", Json::number(s.collisions)));

  if (!o.out_dir.empty()) {
    std::string csv = "run,final_x_mm,final_y_mm,e_x_mm,t_g_s,stopped,resets,confused\n";
    for (const sim::ReturnRun& r : runs) {
      csv += std::to_string(r.run) + "," + fmt(r.final_x_mm, 1) + "," + fmt(r.final_y_mm, 1) + "," +
             fmt(r.e_x_mm, 1) + "," + (r.stopped ? fmt(r.t_g_s, 1) : "-") + "," + (r.stopped ? "1" : "0") + "," +
             std::to_string(r.resets) + "," + (r.confused ? "1" : "0") + "\n";
    }
    if (!make_dir(o.out_dir, &why) || !write_file(o.out_dir + "/results.json", out.dump() + "\n", &why) ||
        !write_file(o.out_dir + "/final_x.csv", csv, &why) ||
        !write_file(o.out_dir + "/table.md", return_table(o, runs, s), &why) ||
        !write_field_picture(o.out_dir + "/field.png", runs.front(), {sim::kStandingRobot}, 6, &why)) {
      return fail("cannot_write", why);
    }
    if (runs.size() > 1 && !gnuplot(histogram_script(o.out_dir, o), &why)) {
      std::fprintf(stderr, "turf simulate: no histogram: %s\n", why.c_str());
    }
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

// ------------------------------------------------------------------ avoidance

// a / b for JSON, null when b is 0.
Json share(int a, int b) { return b > 0 ? num(static_cast<double>(a) / b) : Json(); }

int avoidance_task(const Options& o) {
  if (!o.condition.empty() || o.return_only) {
    return fail(Status::invalid_argument, o.task + " takes no --condition, --runs or return options; " + kUsage, true);
  }
  sim::AvoidOptions ao;
  ao.observe = o.observe;
  ao.seed = o.seed;
  const bool lines = o.task == "avoid-lines";
  ao.minutes = o.minutes > 0 ? o.minutes : lines ? 30 : 20;
  ao.progress = [&o, &ao](double t) {
    if (static_cast<int>(t) % 10 == 0) {
      progress(o, o.task + " (" + observe_name(o.observe) + "): " + fmt(t / 60, 1) + " of " + fmt(ao.minutes, 0) + " min");
    }
  };
  std::string why, md;
  Json out = Json::object();
  out.set("task", Json::string(o.task))
      .set("observe", Json::string(observe_name(o.observe)))
      .set("seed", Json::number(static_cast<double>(o.seed)))
      .set("minutes", num(ao.minutes));
  if (lines) {
    sim::LineAvoidance r;
    if (!sim::run_avoid_lines(ao, &r, &why)) return fail("run_failed", why);
    progress_done(o);
    const int encounters = r.line_encounters + r.wall_encounters, avoided = r.line_avoided + r.wall_avoided;
    out.set("encounters", Json::object()
                              .set("lines", Json::number(r.line_encounters))
                              .set("walls", Json::number(r.wall_encounters))
                              .set("total", Json::number(encounters)))
        .set("avoided", Json::object()
                            .set("lines", Json::number(r.line_avoided))
                            .set("walls", Json::number(r.wall_avoided))
                            .set("total", Json::number(avoided)))
        .set("share_avoided", share(avoided, encounters))
        .set("feet_out", Json::number(r.feet_out))
        .set("wall_hits", Json::number(r.wall_hits))
        .set("stops", Json::number(r.stops))
        .set("early_stops", Json::number(r.early_stops))
        .set("steps", Json::number(r.steps));
    md = "| event (Table 6.1) | count |\n|---|---|\n| line encounters | " + std::to_string(r.line_encounters) +
         " |\n| wall encounters | " + std::to_string(r.wall_encounters) + " |\n| two or more feet out of a line | " +
         std::to_string(r.feet_out) + " |\n| walls met | " + std::to_string(r.wall_hits) +
         " |\n| stopped more than 200 mm + a step before | " + std::to_string(r.early_stops) + " |\n| avoided | " +
         percent(avoided, encounters) + " |\n";
  } else {
    sim::RobotAvoidance r;
    if (!sim::run_avoid_robots(ao, &r, &why)) return fail("run_failed", why);
    progress_done(o);
    out.set("encounters", Json::number(r.encounters))
        .set("avoided", Json::number(r.avoided))
        .set("collisions", Json::number(r.collisions))
        .set("share_avoided", share(r.avoided, r.encounters))
        .set("stops", Json::number(r.stops))
        .set("side_steps", Json::number(r.side_steps))
        .set("line_stops", Json::number(r.line_stops))
        .set("waits", Json::number(r.waits))
        .set("touched_while_turning", Json::number(r.touch_turning))
        .set("touched_unseen", Json::number(r.touch_unseen))
        .set("steps", Json::number(r.steps));
    md = "| event (Table 6.2) | count |\n|---|---|\n| encounters | " + std::to_string(r.encounters) +
         " |\n| avoided | " + std::to_string(r.avoided) + " |\n| touched | " + std::to_string(r.collisions) +
         " |\n| avoided, share | " + percent(r.avoided, r.encounters) + " |\n";
  }
  if (!o.out_dir.empty() && (!make_dir(o.out_dir, &why) || !write_file(o.out_dir + "/results.json", out.dump() + "\n", &why) ||
                             !write_file(o.out_dir + "/table.md", md, &why))) {
    return fail("cannot_write", why);
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace

int simulate_command(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    double v = 0;
    bool first = false;
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--condition" && has_value) {
      o.condition = argv[++i];
    } else if (a == "--runs" && has_value && parse_int(argv[i + 1], 1, 100000, &v)) {
      o.runs = static_cast<int>(v), o.return_only = true, ++i;
    } else if (a == "--seed" && has_value && parse_int(argv[i + 1], 0, 9007199254740992.0, &v)) {
      o.seed = static_cast<std::uint64_t>(v), ++i;
    } else if (a == "--observe" && has_value && parse_choice(argv[i + 1], "model", "frames", &first)) {
      o.observe = first ? sim::ObserveMode::model : sim::ObserveMode::frames, ++i;
    } else if (a == "--line-gate" && has_value && parse_number(argv[i + 1], &v) && v >= 0 && v <= 10000) {
      o.line_gate_mm = v, o.return_only = true, ++i;
    } else if (a == "--kinds" && has_value && parse_choice(argv[i + 1], "known", "unknown", &first)) {
      o.kinds_known = first, o.return_only = true, ++i;
    } else if (a == "--stop-rule" && has_value && parse_choice(argv[i + 1], "printed", "guarded", &first)) {
      o.printed_stop_rule = first, o.return_only = true, ++i;
    } else if (a == "--line-reset" && has_value &&
               (std::string(argv[i + 1]) == "never" || std::string(argv[i + 1]) == "lenser" ||
                std::string(argv[i + 1]) == "thesis")) {
      const std::string r = argv[++i];
      o.line_reset = r == "never" ? ResetRule::never : r == "lenser" ? ResetRule::lenser : ResetRule::thesis;
      o.return_only = true;
    } else if (a == "--minutes" && has_value && parse_number(argv[i + 1], &v) && v > 0 && v <= 600) {
      o.minutes = v, ++i;
    } else if (a == "-o" && has_value) {
      o.out_dir = argv[++i];
    } else if (a.size() > 1 && a[0] == '-') {
      return fail(Status::invalid_argument, "unknown, incomplete or out-of-range option " + a + "; " + kUsage, true);
    } else if (o.task.empty()) {
      o.task = a;
    } else {
      return fail(Status::invalid_argument, kUsage, true);
    }
  }
  if (o.task == "avoid-lines" || o.task == "avoid-robots") return avoidance_task(o);
  if (o.task == "return") {
    if (o.condition.empty()) o.condition = "lines";
    return return_task(o);
  }
  return fail(Status::invalid_argument, (o.task.empty() ? std::string("no task given; ") : "unknown task " + o.task + "; ") + kUsage, true);
}

}  // namespace cli
}  // namespace turf
