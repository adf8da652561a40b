// turf localize LOG.jsonl|- [--seed S] [--reset R] [--line-reset R] [--replace R] [--stop-on-error]
//                [--particles-out DIR]: Sensor Resetting Localization (thesis ch. 4)
// over a log of walking steps, one JSON line a step (eval/localize_run.hpp).
#include <cstdio>

#include "cli/command.hpp"
#include "eval/localize_run.hpp"
#include "host/files.hpp"

namespace turf {
namespace cli {

namespace {

struct LocalizeCommand {
  std::string log;
  eval::LocalizeOptions run;
  bool stop_on_error = false;
};

// One line of `in` (without its '\n' or a '\r' before it); false at the end of the input.
bool read_line(std::FILE* in, std::string* out) {
  out->clear();
  int c = 0;
  bool any = false;
  while ((c = std::fgetc(in)) != EOF) {
    any = true;
    if (c == '\n') break;
    *out += static_cast<char>(c);
  }
  if (!out->empty() && out->back() == '\r') out->pop_back();
  return any;
}

int run(const LocalizeCommand& o) {
  std::FILE* in = o.log == "-" ? stdin : std::fopen(o.log.c_str(), "rb");
  if (in == nullptr) return fail("cannot_read", o.log + ": cannot open");
  std::string why;
  if (!o.run.particles_dir.empty()) host::make_dir(o.run.particles_dir, &why);  // a failure shows at the write
  eval::LocalizeRun filter(o.run);
  eval::Failure f;
  int rc = 0;
  std::string text, out;
  for (int number = 1; rc == 0 && read_line(in, &text); ++number) {
    bool malformed = false;
    if (!filter.line(number, text, &out, &malformed, &f)) {
      rc = fail(f);
      break;
    }
    if (!out.empty()) std::printf("%s\n", out.c_str());
    if (malformed && o.stop_on_error) rc = 1;
  }
  if (rc == 0 && std::ferror(in)) rc = fail("cannot_read", o.log + ": read error");
  if (in != stdin) std::fclose(in);
  if (rc == 0 && !filter.finish(&f)) rc = fail(f);
  return rc;
}

}  // namespace

void add_localize_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<LocalizeCommand>();
  app->description(wrap(
      "turf localize: Sensor Resetting Localization (thesis ch. 4) over a log of walking steps, with the core's "
      "filter of 400 particles."));
  app->add_option("LOG.jsonl", o->log, "the log, one JSON line a step (- reads stdin)")->required();
  app->add_option("--seed", o->run.seed, "the filter's generator seed (default 1)")
      ->type_name("S")
      ->check(CLI::Range(0.0, 4294967295.0));
  app->add_option_function<std::string>(
         "--reset", [o](const std::string& r) { enum_from_name(r.c_str(), &o->run.params.reset); },
         "which samples a poorly explained landmark reading re-places (default lenser)")
      ->type_name("thesis|lenser")
      ->check(CLI::IsMember({"thesis", "lenser"}));
  app->add_option_function<std::string>(
         "--line-reset", [o](const std::string& r) { enum_from_name(r.c_str(), &o->run.params.line_reset); },
         "the same after a wall/line reading (default never: the reading re-places no sample; docs/experiments.md, "
         "\"Line confusion\")")
      ->type_name("thesis|lenser|never")
      ->check(CLI::IsMember({"thesis", "lenser", "never"}));
  app->add_option_function<std::string>(
         "--replace",
         [o](const std::string& r) {
           o->run.params.replace_below_ess = r == "always" ? kQ16One : kDefaultFilterParams.replace_below_ess;
         },
         "resample after a reading only when the effective sample size is below half the samples (default ess), "
         "or after every reading as the thesis does (always)")
      ->type_name("ess|always")
      ->check(CLI::IsMember({"ess", "always"}));
  app->add_flag("--stop-on-error", o->stop_on_error,
                "stop at the first malformed line (exit status 1); by default it is reported and the run goes on");
  app->add_option("--particles-out", o->run.particles_dir,
                  "write DIR/step_0000.csv (the start) and DIR/step_NNNN.csv after step N: x_mm,y_mm,theta_deg,weight "
                  "(weights sum to 1)")
      ->type_name("DIR");
  app->footer(
      "Each line of the log is one step (empty lines are skipped):\n"
      "  {\"odometry\":{\"dx_mm\":X,\"dy_mm\":Y,\"dtheta_deg\":T},\n"
      "   \"observations\":[{\"type\":\"wall\"|\"line\"|\"unknown\",\"lambda_mm\":L,\"zeta_deg\":Z},\n"
      "                   {\"type\":\"landmark\",\"name\":\"pink/sky blue\",\"distance_mm\":D,\"bearing_deg\":B}, ...]}\n"
      "The first line may instead start the filter around a pose (else: uniform over the field):\n"
      "  {\"init\":{\"x_mm\":X,\"y_mm\":Y,\"theta_deg\":T,\"sd_mm\":S,\"sd_deg\":S}}\n"
      "Robot frame as the thesis's: dx to the right, dy forward, dtheta counter-clockwise,\n"
      "\"move, then turn\"; zeta and bearing counter-clockwise from the forward axis. Ranges:\n"
      "|dx|, |dy| <= 1000 mm, |dtheta| <= 180 deg, lambda >= 0, distance > 0, at most 4\n"
      "wall/line and 4 landmark observations a step; landmarks: pink/sky blue, pink/green,\n"
      "pink/yellow, sky blue/pink, green/pink, yellow/pink.\n\n"
      "Prints one line a step: {\"step\":N,\"status\":\"ok\",\"x_mm\",\"y_mm\",\"theta_deg\",\"sd_x_mm\",\n"
      "\"sd_y_mm\",\"sd_theta_deg\",\"resets\":R,\"rejected\":J} (resets: samples re-placed from\n"
      "this step's readings; rejected: readings whose reset could draw no sample), and for a\n"
      "malformed line {\"line\":L,\"status\":\"<name>\",\"error\":\"...\"} (no step taken). Exit status\n"
      "0; 1 when a file cannot be read or written or with --stop-on-error; 2 for bad usage\n"
      "({\"status\":\"<name>\",\"error\":\"...\"}).");
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
