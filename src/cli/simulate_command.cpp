// turf simulate return|avoid-lines|avoid-robots|soak|faults [options]: the thesis's
// task experiments in closed loop (sec. 5.4, 6.2, 6.3) through the whole of
// turf, and the soak; docs/experiments.md and docs/reliability.md describe
// every output and assumption.
#include <csignal>
#include <cstdio>
#include <fstream>

#include "../../bench/frame_pack.hpp"  // the target program's pack format (header-only)

#include "cli/command.hpp"
#include "cli/simulate_options.hpp"
#include "eval/avoidance_report.hpp"
#include "eval/field_picture.hpp"
#include "eval/parallel.hpp"
#include "eval/return_experiment.hpp"
#include "sim/soak_task.hpp"
#include "host/camera_state.hpp"
#include "host/files.hpp"

namespace turf {
namespace cli {

void progress(const SimulateOptions& o, const std::string& text) {
  if (!o.quiet) std::fprintf(stderr, "\r%-78s", text.c_str());
}
void progress_done(const SimulateOptions& o) {
  if (!o.quiet) std::fprintf(stderr, "\n");
}

namespace {

// Runs gnuplot on a script; false (with a message) when it is missing or fails.
bool gnuplot(const std::string& script, std::string* why) {
  std::FILE* p = popen("gnuplot >/dev/null 2>&1", "w");  // its messages would mix with the JSON
  if (p == nullptr) {
    *why = "cannot run gnuplot";
    return false;
  }
  const auto previous = std::signal(SIGPIPE, SIG_IGN);  // a missing gnuplot closes the pipe at once
  std::fputs(script.c_str(), p);
  const int status = pclose(p);
  std::signal(SIGPIPE, previous);
  if (status != 0) {
    *why = "gnuplot failed (is it installed? toolchain/setup plots)";
    return false;
  }
  return true;
}

bool write_return_files(const SimulateOptions& o, const eval::ReturnExperiment& e,
                        const std::vector<sim::ReturnRun>& runs, const eval::ReturnSummary& s, const Json& out,
                        std::string* why) {
  const std::string& dir = o.out_dir;
  if (!host::make_dir(dir, why) || !host::write_file(dir + "/results.json", host::dump_json(out) + "\n", why) ||
      !host::write_file(dir + "/final_x.csv", eval::return_csv(runs), why) ||
      !host::write_file(dir + "/table.md", eval::return_table(e, runs, s), why) ||
      !eval::write_field_picture(dir + "/field.png", runs.front(), {sim::kStandingRobot}, 6, why)) {
    return false;
  }
  std::string no_plot;
  if (runs.size() > 1 && !gnuplot(eval::histogram_script(dir, e), &no_plot)) {
    std::fprintf(stderr, "turf simulate: no histogram: %s\n", no_plot.c_str());
  }
  return true;
}

// Bad usage (exit 2) when the fault asked for needs frames mode and the model is asked for.
bool refuse_fault_without_frames(const SimulateOptions& o, const CLI::App& app, int* status) {
  if (o.observe == sim::ObserveMode::frames || !sim::fault_needs_frames(o.fault)) return false;
  *status = fail(Status::invalid_argument,
                 std::string("--fault ") + sim::fault_name(o.fault) + " needs --observe frames; " + usage_line(app), true);
  return true;
}

int return_task(const SimulateOptions& o, const CLI::App& app) {
  int refused = 0;
  if (refuse_fault_without_frames(o, app, &refused)) return refused;
  eval::ReturnExperiment e;
  e.options.condition = o.condition;
  e.options.observe = o.observe;
  e.options.seed = o.seed;
  e.options.line_gate_mm = o.line_gate_mm;
  e.options.model_kinds_known = o.kinds_known;
  e.options.filter.line_reset = o.line_reset;
  e.options.head = o.head;
  e.options.start = o.start;
  if (o.seconds > 0) {
    e.options.max_seconds = o.seconds;
  } else if (o.start == sim::ReturnStart::uniform) {
    e.options.max_seconds = 60;
  }
  // Within the options' ranges (1 .. 90 deg, (0, 1], 1 .. 4), so the q16 values fit and pass check_filter_params.
  if (o.landmark_bearing_sd_deg > 0) {
    (void)host::degrees_to_q16(o.landmark_bearing_sd_deg, &e.options.filter.landmark_bearing_sd_deg_q16);
  }
  if (o.landmark_distance_sd > 0) {
    e.options.filter.landmark_distance_sd = static_cast<uq16>(o.landmark_distance_sd * 65536 + 0.5);
  }
  if (o.line_zeta_sd_scale > 0) e.options.filter.line_zeta_sd_scale = static_cast<uq16>(o.line_zeta_sd_scale * 65536 + 0.5);
  if (o.printed_stop_rule) e.options.stop_max_sd_mm = 0;
  e.options.fault = o.fault;
  e.runs = o.runs;
  e.jobs = o.jobs;
  e.trace_first = !o.out_dir.empty();
  e.progress = [&o](const std::string& text) { progress(o, text); };
  std::vector<sim::ReturnRun> runs;
  eval::Failure f;
  const bool ran = eval::run_return_experiment(e, &runs, &f);
  progress_done(o);
  if (!ran) return fail(f);
  const eval::ReturnSummary s = eval::summarize(runs);
  const Json out = eval::return_json(e, runs, s);
  std::string why;
  if (!o.out_dir.empty() && !write_return_files(o, e, runs, s, out, &why)) return fail("cannot_write", why);
  const int printed = print_json(out);
  for (const sim::ReturnRun& r : runs) {
    if (r.broken > 0) return 1;  // a core call or the filter broke a promise (the run's "broken")
  }
  return printed;
}

int avoidance_task(const SimulateOptions& o, bool lines, const CLI::App& app) {
  int refused = 0;
  if (lines && refuse_fault_without_frames(o, app, &refused)) return refused;
  sim::AvoidOptions ao;
  ao.observe = o.observe;
  ao.seed = o.seed;
  ao.minutes = o.minutes > 0 ? o.minutes : lines ? 30 : 20;
  const char* task = lines ? "avoid-lines" : "avoid-robots";
  ao.progress = [&o, &ao, task](double t) {
    if (static_cast<int>(t) % 10 == 0) {
      progress(o, std::string(task) + " (" + sim::observe_name(o.observe) + "): " + eval::fmt(t / 60, 1) + " of " +
                      eval::fmt(ao.minutes, 0) + " min");
    }
  };
  ao.fault = lines ? o.fault : sim::FaultClass::none;
  Json out = eval::avoidance_json(task, ao);
  std::string why, table;
  long broken = 0;
  if (lines) {
    sim::LineAvoidance r;
    const bool ran = sim::run_avoid_lines(ao, &r, &why);
    progress_done(o);
    if (!ran) return fail("run_failed", why);
    eval::add_line_avoidance(r, &out);
    table = eval::line_avoidance_table(r);
    broken = r.broken;
  } else {
    sim::RobotAvoidance r;
    const bool ran = sim::run_avoid_robots(ao, &r, &why);
    progress_done(o);
    if (!ran) return fail("run_failed", why);
    eval::add_robot_avoidance(r, &out);
    table = eval::robot_avoidance_table(r);
  }
  if (!o.out_dir.empty() &&
      (!host::make_dir(o.out_dir, &why) || !host::write_file(o.out_dir + "/results.json", host::dump_json(out) + "\n", &why) ||
       !host::write_file(o.out_dir + "/table.md", table, &why))) {
    return fail("cannot_write", why);
  }
  const int printed = print_json(out);
  return broken > 0 ? 1 : printed;  // a core call broke a promise
}

// The soak's frames for the target program: a TURFFP02 pack (bench/frame_pack.hpp),
// each record the camera state as the robot read it, the step's odometry and the frame.
class SoakPack {
 public:
  bool open(const std::string& path, long frames, CameraKind kind, std::string* why) {
    kind_ = kind;
    out_.open(path, std::ios::binary);
    std::uint8_t header[bench::kFramePackHeader];
    for (int i = 0; i < 8; ++i) header[i] = static_cast<std::uint8_t>(bench::kFramePackWithOdometryMagic[i]);
    bench::put_u32(header + 8, static_cast<std::uint32_t>(frames));
    out_.write(reinterpret_cast<const char*>(header), sizeof header);
    if (!out_) *why = "cannot write " + path;
    return static_cast<bool>(out_);
  }
  bool add(const Frame& frame, const host::CameraState& head, const FrameInput& input, std::string* why) {
    bench::PackedFrame f{};
    if (!host::degrees_to_q16(head.tilt_deg, &f.tilt_q16) || !host::degrees_to_q16(head.pan_deg, &f.pan_q16) ||
        !host::degrees_to_q16(head.roll_deg, &f.roll_q16)) {
      *why = "a head angle out of range";
      return false;
    }
    // The record must give the target program the call's own input, to the bit.
    const HeadAngles back = f.head();
    if (back.tilt.bam != input.head.tilt.bam || back.pan.bam != input.head.pan.bam || back.roll.bam != input.head.roll.bam) {
      *why = "the pack's q16 degrees do not give back the call's head angles";
      return false;
    }
    f.legs = input.legs;
    f.kind = kind_;
    std::uint8_t words[4 * (bench::kFramePackStateWords + bench::kFramePackOdometryWords)];
    bench::encode_record_words(f, &input.odometry, words);
    out_.write(reinterpret_cast<const char*>(words), sizeof words);
    out_.write(reinterpret_cast<const char*>(&frame), sizeof frame);
    if (!out_) *why = "cannot write the pack";
    return static_cast<bool>(out_);
  }

 private:
  std::ofstream out_;
  CameraKind kind_ = CameraKind::pinhole;
};

// The soak (docs/reliability.md): its counts, faults and error windows.
int soak_task(const SimulateOptions& o) {
  sim::SoakOptions so;
  so.seed = o.seed;
  so.minutes = o.minutes > 0 ? o.minutes : 120;
  so.window_minutes = o.window_minutes;
  SoakPack pack;
  std::string pack_error;
  if (!o.pack.empty()) {
    if (!pack.open(o.pack, sim::soak_frames(so.minutes), so.render.camera, &pack_error)) return fail("cannot_write", pack_error);
    so.record = [&pack](const Frame& f, const host::CameraState& h, const FrameInput& in, std::string* why) {
      return pack.add(f, h, in, why);
    };
  }
  so.progress = [&o, &so](long frame, double t) {
    if (frame % 120 == 0) progress(o, "soak: " + eval::fmt(t / 60, 0) + " of " + eval::fmt(so.minutes, 0) + " min");
  };
  sim::SoakReport r;
  std::string why;
  const bool ran = sim::run_soak(so, &r, &why);
  progress_done(o);
  if (!ran) return fail("run_failed", why);
  Json windows = Json::array();
  for (const sim::SoakWindow& w : r.windows) {
    windows.push_back(Json{{"from_min", w.from_min}, {"to_min", w.to_min}, {"frames", w.frames},
                           {"error_median_mm", w.median_mm}, {"error_p90_mm", w.p90_mm}, {"error_worst_mm", w.worst_mm},
                           {"heading_median_deg", w.median_deg}, {"heading_p90_deg", w.p90_deg}});
  }
  char digest[19];
  std::snprintf(digest, sizeof digest, "0x%016llx", static_cast<unsigned long long>(r.digest));
  const Json out{{"task", "soak"},
                 {"seed", o.seed},
                 {"minutes", so.minutes},
                 {"frames", r.frames},
                 {"faults", r.faults},
                 {"first_faults", r.first_faults},
                 {"estimate_outside_field", r.estimate_outside},
                 {"estimate_outside_worst_mm", r.estimate_outside_worst_mm},
                 {"statuses", r.statuses},
                 {"line_readings", r.line_readings},
                 {"landmark_readings", r.landmark_readings},
                 {"robots_seen", r.robots_seen},
                 {"replaced", r.replaced},
                 {"wall_contacts", r.wall_contacts},
                 {"collisions", r.collisions},
                 {"windows", windows},
                 {"stable", r.stable},
                 {"digest", digest}};
  if (!o.out_dir.empty() &&
      (!host::make_dir(o.out_dir, &why) || !host::write_file(o.out_dir + "/results.json", host::dump_json(out) + "\n", &why))) {
    return fail("cannot_write", why);
  }
  const int printed = print_json(out);
  return r.faults > 0 || !r.stable ? 1 : printed;  // a broken promise or a drifting error fails the run
}

void add_fault_option(CLI::App* app, SimulateOptions* o) {
  add_choice(app, "--fault", &o->fault, sim::kFaultClassNames,
             "a fault injected into the loop (docs/reliability.md, \"Faults in the loop\"; default none); the "
             "frame and joint faults need --observe frames");
}

void add_return_options(CLI::App* app, SimulateOptions* o) {
  add_choice(app, "--condition", &o->condition, sim::kReturnConditionNames,
             "what the filter is given: odometry alone, landmarks, walls/lines or both (default lines)");
  app->add_option("--runs", o->runs, "runs (default 10, the thesis's)")->type_name("N")->check(CLI::Range(1, 100000));
  app->add_option("--jobs", o->jobs, "runs at once (default: one a core); the results do not depend on it")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  app->add_option_function<std::string>(
         "--kinds", [o](const std::string& k) { o->kinds_known = k == "known"; },
         "model: a reading says \"line\" (default), or \"unknown\" as the thesis's simulator had it (sec. 5.4.2)")
      ->type_name("known|unknown")
      ->check(CLI::IsMember({"known", "unknown"}));
  add_choice(app, "--line-reset", &o->line_reset, kResetRuleNames,
             "the reset after a wall/line reading: the thesis's (all samples when every weight is 0), Lenser's, or "
             "none (default, the library's: a reading no sample explains is dropped); landmarks keep Lenser's");
  app->add_option("--line-gate", o->line_gate_mm,
                  "weigh walls/lines only while the estimate's spread is below MM (the thesis's remedy for line "
                  "confusion, sec. 6.3 b); default 0: always")
      ->type_name("MM")
      ->check(CLI::Range(0.0, 10000.0));
  app->add_option_function<std::string>(
         "--stop-rule", [o](const std::string& r) { o->printed_stop_rule = r == "printed"; },
         "stop when mean x + sd x > 870 and sd x <= 300 mm (default), or the rule as printed (mean x + sd x > 870 "
         "alone)")
      ->type_name("guarded|printed")
      ->check(CLI::IsMember({"guarded", "printed"}));
  add_choice(app, "--head", &o->head, sim::kHeadModeNames,
             "where the head looks once measuring: the thesis's pan schedule (default), or the active head "
             "(choose_head: the view whose readings would tell the samples most, docs/head.md)");
  add_choice(app, "--start", &o->start, sim::kReturnStartNames,
             "thesis: the set-up of sec. 6.3 (default); uniform: global localization, the robot anywhere and the "
             "samples uniform, no stop; the JSON adds the share localized and the median steps to it");
  app->add_option("--seconds", o->seconds, "the longest run in simulated seconds (default 600; 60 with --start uniform)")
      ->type_name("S")
      ->check(CLI::Range(1.0, 36000.0));
  add_fault_option(app, o);
  app->add_option("--landmark-bearing-sd", o->landmark_bearing_sd_deg,
                  "the filter's landmark bearing sd in degrees (default: the library's, 2)")
      ->type_name("DEG")
      ->check(CLI::Range(1.0, 90.0));
  app->add_option("--landmark-distance-sd", o->landmark_distance_sd,
                  "the filter's landmark distance sd as a share of the distance (default: the library's, 0.05)")
      ->type_name("SHARE")
      ->check(CLI::Range(0.0001, 1.0));
  app->add_option("--line-zeta-sd-scale", o->line_zeta_sd_scale,
                  "the filter's wall/line sigma_zeta as a multiple of eq. 4.3.13's (default: the library's, 1.8; "
                  "1 is the thesis's)")
      ->type_name("SCALE")
      ->check(CLI::Range(1.0, 4.0));
}

}  // namespace

void add_simulate_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<SimulateOptions>();
  app->description(wrap(
      "turf simulate: the thesis's task experiments in closed loop, through the whole of turf (the walker, its "
      "camera, the wall/line and robot steps, SRL). Prints the results JSON (docs/experiments.md) on stdout. Exit "
      "status 0; 1 when a run fails or a file cannot be written; 2 for bad usage."));
  app->require_subcommand(1);
  add_choice(app, "--observe", &o->observe, sim::kObserveModeNames,
             "model: the thesis's simulator's readings from the true pose with the noise of eq. 4.3.12-4.3.13 "
             "(default); frames: a frame rendered at the true pose, through the core's wall/line, robot and "
             "landmark steps (nothing modelled)");
  app->add_option("--seed", o->seed, "the same seed gives the same bytes (default 1)")
      ->type_name("S")
      ->check(CLI::Range(0.0, 9007199254740992.0));
  app->add_flag("--quiet", o->quiet, "no progress line on stderr");
  app->add_option("-o", o->out_dir,
                  "write DIR/results.json and the task's tables, CSV and pictures (return: table.md, final_x.csv, "
                  "field.png of run 0, and with more than one run histogram.png, by gnuplot; avoid-*: table.md)")
      ->type_name("DIR");
  CLI::App* ret = app->add_subcommand(
      "return", wrap(
      "walk back from (-950, 0, 90) to one's own penalty line x = 950, avoiding the robot standing at (0, 0, 90) "
      "(sec. 5.4.2, 6.3: Fig. 5.20, Table 6.3)"));
  add_return_options(ret, o.get());
  ret->callback([o, exit_status, ret] { *exit_status = return_task(*o, *ret); });
  for (const bool lines : {true, false}) {
    CLI::App* avoid = app->add_subcommand(
        lines ? "avoid-lines" : "avoid-robots",
        wrap(lines ? "walk between the halfway and the penalty line, stopping and turning when a wall/line is within 200 mm "
                "(sec. 6.2.1, Table 6.1)"
              : "a stop-type and a side-step-type robot walking in one half (L_f = 500, L_s = 300 mm; sec. 6.2.2, "
                "Table 6.2)"));
    avoid->add_option("--minutes", o->minutes, "simulated minutes (default 30 for lines, 20 for robots)")
        ->type_name("M")
        ->check(CLI::Range(0.001, 600.0));
    if (lines) add_fault_option(avoid, o.get());
    avoid->callback([o, exit_status, lines, avoid] { *exit_status = avoidance_task(*o, lines, *avoid); });
  }
  CLI::App* soak = app->add_subcommand(
      "soak", wrap("wander the field for hours in frames mode, one process_frame call a step, every call checked "
                   "against the library's promises; the localization error by window (docs/reliability.md, \"Soak\"). Exit "
                   "status 1 when a frame broke one, or when the last window's error is not within 1.5 times the first's"));
  soak->add_option("--minutes", o->minutes, "simulated minutes (default 120: 14,400 frames)")
      ->type_name("M")
      ->check(CLI::Range(0.01, 6000.0));
  soak->add_option("--window", o->window_minutes, "the error's windows, minutes (default 20)")
      ->type_name("M")
      ->check(CLI::Range(0.01, 6000.0));
  soak->add_option("--pack", o->pack,
                   "also write every frame, the camera state and the step's odometry to FILE, a TURFFP02 frame pack "
                   "for the target program (bench/frame_pack.hpp; 21 KB a frame)")
      ->type_name("FILE");
  soak->callback([o, exit_status] { *exit_status = soak_task(*o); });
  add_faults_subcommand(app, o, exit_status);
  for (CLI::App* task : app->get_subcommands([](const CLI::App*) { return true; })) task->fallthrough();
}

}  // namespace cli
}  // namespace turf
