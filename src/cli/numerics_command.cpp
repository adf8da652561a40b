// turf numerics [--markdown] [--cycles TSV]
// The accuracy table of the integer numerics against libm (the figures of
// docs/numerics.md). With --cycles, adds the VR4300 cycles per call from a
// `toolchain/cycles --format tsv` report (make numerics-table does both).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "reference/numerics_accuracy.hpp"

namespace turf {
namespace cli {

namespace {

// function name -> "median [min-max]" cycles per call, from the TSV rows
// "function calls insns_median insns_min insns_max cycles_median cycles_min cycles_max".
bool read_cycles(const char* path, std::map<std::string, std::string>* out) {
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

}  // namespace

int numerics_command(int argc, char** argv) {
  bool markdown = false;
  const char* cycles_path = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0) {
      markdown = true;
    } else if (std::strcmp(argv[i], "--cycles") == 0 && i + 1 < argc) {
      cycles_path = argv[++i];
    } else {
      std::fprintf(stderr, "usage: turf numerics [--markdown] [--cycles TSV]\n");
      return 2;
    }
  }
  std::map<std::string, std::string> cycles;
  if (cycles_path != nullptr && !read_cycles(cycles_path, &cycles)) {
    std::fprintf(stderr, "turf numerics: cannot read %s\n", cycles_path);
    return 1;
  }
  const char* row = markdown ? "| %s | %s | %s | %s | %s | %s | %s |\n" : "%-17s %-10s %9s %10s %9s %-30s %s\n";
  std::printf(row, "function", "unit", "points", "worst", "required", "VR4300 cycles median [min-max]", "worst at");
  if (markdown) std::printf("|---|---|---:|---:|---:|---:|---|\n");
  int failures = 0;
  for (const ref::Accuracy& a : ref::numerics_accuracy()) {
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

}  // namespace cli
}  // namespace turf
