// turf numerics [--markdown] [--cycles TSV]: the accuracy table of the integer
// numerics against libm (the figures of docs/numerics.md). With --cycles, adds
// the VR4300 cycles per call from a `toolchain/cycles --format tsv` report
// (make numerics-table does both).
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/command.hpp"
#include "eval/numerics_accuracy.hpp"

namespace turf {
namespace cli {

namespace {

struct NumericsOptions {
  bool markdown = false;
  std::string cycles;
};

// function name -> "median [min-max]" cycles per call, from the TSV rows
// "function calls insns_median insns_min insns_max cycles_median cycles_min cycles_max".
bool read_cycles(const std::string& path, std::map<std::string, std::string>* out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name, calls, insns, insns_min, insns_max, cycles, cycles_min, cycles_max;
    if (!(fields >> name >> calls >> insns >> insns_min >> insns_max >> cycles >> cycles_min >> cycles_max) ||
        name == "function") {
      continue;
    }
    if (name.rfind("turf::", 0) == 0) name = name.substr(6);
    (*out)[name] = cycles + " [" + cycles_min + "-" + cycles_max + "]";
  }
  return true;
}

std::string bound_text(double v) {
  char buf[32];
  if (v == 0.0) return "exact";
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

int run(const NumericsOptions& o) {
  std::map<std::string, std::string> cycles;
  if (!o.cycles.empty() && !read_cycles(o.cycles, &cycles)) {
    std::fprintf(stderr, "turf numerics: cannot read %s\n", o.cycles.c_str());
    return 1;
  }
  const char* row = o.markdown ? "| %s | %s | %s | %s | %s | %s | %s |\n" : "%-17s %-10s %9s %10s %9s %-30s %s\n";
  std::printf(row, "function", "unit", "points", "worst", "required", "VR4300 cycles median [min-max]", "worst at");
  if (o.markdown) std::printf("|---|---|---:|---:|---:|---:|---|\n");
  int failures = 0;
  for (const eval::Accuracy& a : eval::numerics_accuracy()) {
    const bool ok = a.worst <= a.promised && a.mismatches == 0;
    failures += ok ? 0 : 1;
    const auto c = cycles.find(a.function);
    const std::string worst = a.mismatches ? std::to_string(a.mismatches) + " wrong" : bound_text(a.worst);
    std::printf(row, a.function.c_str(), a.unit.c_str(), std::to_string(a.points).c_str(), worst.c_str(),
                bound_text(a.required).c_str(), c == cycles.end() ? "-" : c->second.c_str(),
                a.worst_at.empty() ? "-" : a.worst_at.c_str());
  }
  if (failures) std::fprintf(stderr, "turf numerics: %d function(s) outside their documented bound\n", failures);
  return failures ? 1 : 0;
}

}  // namespace

void add_numerics_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<NumericsOptions>();
  app->description(wrap("turf numerics: the accuracy of the core's integer numerics against libm (docs/numerics.md)."));
  app->add_flag("--markdown", o->markdown, "the table as markdown");
  app->add_option("--cycles", o->cycles, "add the cycles per call of a `toolchain/cycles --format tsv` report")
      ->type_name("TSV");
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
