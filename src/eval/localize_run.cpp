#include "eval/localize_run.hpp"

#include <cstdio>

#include "eval/stats.hpp"
#include "host/files.hpp"

namespace turf {
namespace eval {

namespace {

// DIR/step_NNNN.csv: every particle as x_mm,y_mm,theta_deg,weight.
bool write_particles(const std::string& dir, int step, const ParticleFilter& filter, Failure* f) {
  double total = 0;
  for (const Particle& q : filter.particles) total += q.weight;
  std::string csv = "x_mm,y_mm,theta_deg,weight\n";
  for (const Particle& q : filter.particles) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%.9g\n", fmt(q.pose.x / 16.0, 4).c_str(), fmt(q.pose.y / 16.0, 4).c_str(),
                  fmt(angle_to_deg_q16(q.pose.theta) / 65536.0, 4).c_str(), total > 0 ? q.weight / total : 0.0);
    csv += buf;
  }
  char name[32];
  std::snprintf(name, sizeof name, "/step_%04d.csv", step);
  std::string why;
  return host::write_file(dir + name, csv, &why) || fail(f, "cannot_write", why);
}

Json step_json(int step, Status status, const StepResult& r) {
  const PoseEstimate& e = r.estimate;
  Json out = {{"step", step}, {"status", status_name(status)}};
  if (status == Status::ok) {
    out["x_mm"] = num(e.mean.x / 16.0);
    out["y_mm"] = num(e.mean.y / 16.0);
    out["theta_deg"] = num(angle_to_deg_q16(e.mean.theta) / 65536.0);
    out["sd_x_mm"] = num(e.sd_x / 16.0);
    out["sd_y_mm"] = num(e.sd_y / 16.0);
    out["sd_theta_deg"] = num(e.sd_theta_deg_q16 / 65536.0);
  } else {
    out["error"] = "no estimate: the weights sum to 0 or the headings cancel";
  }
  out["resets"] = r.replaced;
  out["rejected"] = r.rejected;
  return out;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

}  // namespace

LocalizeRun::LocalizeRun(LocalizeOptions options)
    : options_(std::move(options)),
      filter_(std::make_unique<ParticleFilter>()),
      workspace_(std::make_unique<FilterWorkspace>()) {}

LocalizeRun::~LocalizeRun() = default;

bool LocalizeRun::start(const Init* init, Failure* f) {
  const Status s = init != nullptr ? init_gaussian(options_.seed, options_.params, init->mean, init->sd_mm,
                                                   init->sd_deg_q16, filter_.get())
                                   : init_uniform(options_.seed, options_.params, filter_.get());
  started_ = true;
  if (s != Status::ok) return fail(f, s, "the filter could not start");
  return options_.particles_dir.empty() || write_particles(options_.particles_dir, 0, *filter_, f);
}

bool LocalizeRun::step(const Odometry& odometry, const StepReadings& readings, std::string* out, Problem* p,
                       Failure* f) {
  if (!started_ && !start(nullptr, f)) return false;
  StepResult result{};
  const Status s = srl_step(odometry, readings, filter_.get(), workspace_.get(), &result);
  if (s != Status::ok && s != Status::domain_error) {  // refused: nothing changed
    bad(p, status_name(s), "the core refused the step");
    return true;
  }
  ++steps_;  // domain_error: the step was taken, with no estimate
  *out = host::dump_json(step_json(steps_, s, result));
  return options_.particles_dir.empty() || write_particles(options_.particles_dir, steps_, *filter_, f);
}

bool LocalizeRun::line(int number, const std::string& text, std::string* out, bool* malformed, Failure* f) {
  out->clear();
  *malformed = false;
  if (blank(text)) return true;
  Problem p;
  Json line;
  std::string why;
  if (!host::parse_json(text, &line, &why)) {
    const std::string prefix = "line 1, ";  // parse_json counts lines within the text: one here
    if (why.compare(0, prefix.size(), prefix) == 0) why = why.substr(prefix.size());
    bad(&p, "bad_json", "bad JSON: " + why);
  } else if (is_init_line(line)) {
    Init init{};
    if (started_) {
      bad(&p, "bad_line", "an init line must be the log's first line (the filter has started)");
    } else if (parse_init(line, &init, &p)) {
      return start(&init, f);
    }
  } else {
    Odometry odometry{};
    StepReadings readings{};
    if (parse_step(line, &odometry, &readings, &p)) {
      if (!step(odometry, readings, out, &p, f)) return false;
      if (!out->empty()) return true;
    }
  }
  if (!started_ && !start(nullptr, f)) return false;  // a malformed first line: the filter starts uniform
  *malformed = true;
  *out = host::dump_json(Json{{"line", number}, {"status", p.status}, {"error", p.error}});
  return true;
}

bool LocalizeRun::finish(Failure* f) { return started_ || start(nullptr, f); }

}  // namespace eval
}  // namespace turf
