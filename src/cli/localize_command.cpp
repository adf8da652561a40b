// turf localize LOG.jsonl|- [--seed S] [--reset thesis|lenser] [--replace ess|always] [--stop-on-error]
//               [--particles-out DIR]
// Sensor Resetting Localization (thesis ch. 4) over a log of walking steps:
// one JSON line in a step (odometry and observations), one JSON line out a
// step (the estimate); docs/localization.md ("Command line") describes every
// field, unit and rounding.
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <string>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/experiment.hpp"
#include "cli/localize_log.hpp"
#include "sim/json.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf localize LOG.jsonl|- [--seed S] [--reset thesis|lenser] [--replace ess|always] "
    "[--stop-on-error] [--particles-out DIR]";

constexpr const char* kHelp = R"(turf localize: Sensor Resetting Localization (thesis ch. 4) over a log of
walking steps, with the core's filter of 400 particles.

usage: turf localize LOG.jsonl|- [options]      (- reads the log from stdin)

Each line of the log is one step (empty lines are skipped):
  {"odometry":{"dx_mm":X,"dy_mm":Y,"dtheta_deg":T},
   "observations":[{"type":"wall"|"line"|"unknown","lambda_mm":L,"zeta_deg":Z},
                   {"type":"landmark","name":"pink/sky blue","distance_mm":D,"bearing_deg":B}, ...]}
The first line may instead start the filter around a pose (else: uniform over the field):
  {"init":{"x_mm":X,"y_mm":Y,"theta_deg":T,"sd_mm":S,"sd_deg":S}}
Robot frame as the thesis's: dx to the right, dy forward, dtheta counter-clockwise,
"move, then turn"; zeta and bearing counter-clockwise from the forward axis. Ranges:
|dx|, |dy| <= 1000 mm, |dtheta| <= 180 deg, lambda >= 0, distance > 0, at most 4
wall/line and 4 landmark observations a step; landmarks: pink/sky blue, pink/green,
pink/yellow, sky blue/pink, green/pink, yellow/pink.

Options:
  --seed S               the filter's generator seed, 0 .. 4294967295 (default 1)
  --reset thesis|lenser  which samples a poor reading re-places (default lenser)
  --replace ess|always   resample after a reading only when the effective sample size
                         is below half the samples (default ess), or after every
                         reading as the thesis does (always)
  --stop-on-error        stop at the first malformed line (exit status 1); by default
                         it is reported and the run goes on
  --particles-out DIR    write DIR/step_0000.csv (the start) and DIR/step_NNNN.csv after
                         step N: x_mm,y_mm,theta_deg,weight (weights sum to 1)

Prints one line a step: {"step":N,"status":"ok","x_mm","y_mm","theta_deg","sd_x_mm",
"sd_y_mm","sd_theta_deg","resets":R,"rejected":J} (resets: samples re-placed from
this step's readings; rejected: readings whose reset could draw no sample), and for a
malformed line {"line":L,"status":"<name>","error":"..."} (no step taken). Exit status
0; 1 when a file cannot be read or written or with --stop-on-error; 2 for bad usage
({"status":"<name>","error":"..."}).
)";

using sim::Json;

constexpr std::int32_t kDefaultSeed = 1;

// DIR/step_NNNN.csv: every particle as x_mm,y_mm,theta_deg,weight.
bool write_particles(const std::string& dir, int step, const ParticleFilter& f, std::string* error) {
  double total = 0;
  for (const Particle& q : f.particles) total += q.weight;
  std::string csv = "x_mm,y_mm,theta_deg,weight\n";
  for (const Particle& q : f.particles) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%.9g\n", fmt(q.pose.x / 16.0, 4).c_str(), fmt(q.pose.y / 16.0, 4).c_str(),
                  fmt(angle_to_deg_q16(q.pose.theta) / 65536.0, 4).c_str(), total > 0 ? q.weight / total : 0.0);
    csv += buf;
  }
  char name[32];
  std::snprintf(name, sizeof name, "/step_%04d.csv", step);
  return write_file(dir + name, csv, error);
}

Json step_json(int step, const char* status, const StepResult& r) {
  const PoseEstimate& e = r.estimate;
  Json out = Json::object();
  out.set("step", Json::number(step)).set("status", Json::string(status));
  if (std::string(status) == "ok") {
    out.set("x_mm", num(e.mean.x / 16.0))
        .set("y_mm", num(e.mean.y / 16.0))
        .set("theta_deg", num(angle_to_deg_q16(e.mean.theta) / 65536.0))
        .set("sd_x_mm", num(e.sd_x / 16.0))
        .set("sd_y_mm", num(e.sd_y / 16.0))
        .set("sd_theta_deg", num(e.sd_theta_deg_q16 / 65536.0));
  } else {
    out.set("error", Json::string("no estimate: the weights sum to 0 or the headings cancel"));
  }
  return out.set("resets", Json::number(r.replaced)).set("rejected", Json::number(r.rejected));
}

void report(int line_number, const Problem& p) {
  std::printf("{\"line\":%d,\"status\":%s,\"error\":%s}\n", line_number, json_string(p.status).c_str(),
              json_string(p.error).c_str());
}

// One line of the log from `in` (without its '\n' or a '\r' before it);
// false at the end of the input.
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

bool blank(const std::string& s) {
  for (char c : s) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

}  // namespace

int localize_command(int argc, char** argv) {
  std::string log_path, particles_dir;
  double seed = kDefaultSeed;
  FilterParams params = kDefaultFilterParams;
  bool stop_on_error = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    bool thesis = false;
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--seed" && i + 1 < argc && parse_number(argv[i + 1], &seed)) {
      if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed)) {
        return fail(Status::invalid_argument, "--seed is a whole number from 0 to 4294967295", true);
      }
      ++i;
    } else if (a == "--reset" && i + 1 < argc && parse_choice(argv[i + 1], "thesis", "lenser", &thesis)) {
      params.reset = params.line_reset = thesis ? ResetRule::thesis : ResetRule::lenser;
      ++i;
    } else if (a == "--replace" && i + 1 < argc && parse_choice(argv[i + 1], "always", "ess", &thesis)) {
      params.replace_below_ess = thesis ? kQ16One : kDefaultFilterParams.replace_below_ess;
      ++i;
    } else if (a == "--stop-on-error") {
      stop_on_error = true;
    } else if (a == "--particles-out" && i + 1 < argc) {
      particles_dir = argv[++i];
    } else if (a.size() > 1 && a[0] == '-') {
      return fail(Status::invalid_argument, "unknown or incomplete option " + a + "; " + kUsage, true);
    } else if (log_path.empty()) {
      log_path = a;
    } else {
      return fail(Status::invalid_argument, kUsage, true);
    }
  }
  if (log_path.empty()) return fail(Status::invalid_argument, std::string("no log given; ") + kUsage, true);
  std::FILE* in = log_path == "-" ? stdin : std::fopen(log_path.c_str(), "rb");
  if (in == nullptr) return fail("cannot_read", log_path + ": cannot open");
  if (!particles_dir.empty()) mkdir(particles_dir.c_str(), 0777);  // may exist; a failure shows at the write

  const auto filter = std::make_unique<ParticleFilter>();
  const auto workspace = std::make_unique<FilterWorkspace>();
  const auto seed32 = static_cast<std::uint32_t>(seed);
  bool started = false;
  int steps = 0, rc = 0;
  // Starts the filter (uniform unless `init`); the particles of step 0.
  const auto start = [&](const Init* init) -> bool {
    const Status s = init != nullptr
                         ? init_gaussian(seed32, params, init->mean, init->sd_mm, init->sd_deg_q16, filter.get())
                         : init_uniform(seed32, params, filter.get());
    started = true;
    std::string why;
    if (s != Status::ok) {
      rc = fail(s, "the filter could not start");
      return false;
    }
    if (!particles_dir.empty() && !write_particles(particles_dir, 0, *filter, &why)) {
      rc = fail("cannot_write", why);
      return false;
    }
    return true;
  };

  std::string text;
  for (int line_number = 1; read_line(in, &text); ++line_number) {
    if (blank(text)) continue;
    Problem p;
    Json line;
    std::string why;
    if (!sim::parse_json(text, &line, &why)) {
      const std::string prefix = "line 1, ";  // parse_json counts lines within the text: one here
      if (why.compare(0, prefix.size(), prefix) == 0) why = why.substr(prefix.size());
      bad(&p, "bad_json", "bad JSON: " + why);
    } else if (is_init_line(line)) {
      Init init{};
      if (started) {
        bad(&p, "bad_line", "an init line must be the log's first line (the filter has started)");
      } else if (parse_init(line, &init, &p)) {
        if (!start(&init)) break;
        continue;
      }
    } else {
      Odometry odometry{};
      StepReadings readings{};
      if (parse_step(line, &odometry, &readings, &p)) {
        if (!started && !start(nullptr)) break;
        StepResult result{};
        const Status s = srl_step(odometry, readings, filter.get(), workspace.get(), &result);
        if (s == Status::ok || s == Status::domain_error) {  // domain_error: the step was taken, no estimate
          ++steps;
          std::printf("%s\n", step_json(steps, s == Status::ok ? "ok" : "domain_error", result).dump().c_str());
          if (!particles_dir.empty() && !write_particles(particles_dir, steps, *filter, &why)) {
            rc = fail("cannot_write", why);
            break;
          }
          continue;
        }
        bad(&p, status_name(s), "the core refused the step");  // nothing changed
      }
    }
    if (!started && !start(nullptr)) break;  // a malformed first line: the filter starts uniform
    report(line_number, p);
    if (stop_on_error) {
      rc = 1;
      break;
    }
  }
  if (rc == 0 && std::ferror(in)) rc = fail("cannot_read", log_path + ": read error");
  if (in != stdin) std::fclose(in);
  if (rc == 0 && !started) start(nullptr);  // an empty log: the start's particles all the same
  return rc;
}

}  // namespace cli
}  // namespace turf
