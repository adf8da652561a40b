// turf: the command-line tool. `turf help` lists the subcommands.
#include <cstdio>
#include <cstring>

#include "cli/commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int argc, char** argv);
  const char* summary;
};

const Command kCommands[] = {
    {"numerics", turf::cli::numerics_command,
     "accuracy of the integer numerics against libm [--markdown] [--cycles TSV]"},
    {"ground", turf::cli::ground_command,
     "image point -> field point and image tilt: --tilt --pan --roll (--legs | --posture) X Y"},
    {"error-analysis", turf::cli::error_analysis_command,
     "thesis sec. 5.2 (Fig. 5.1-5.3) as CSV: --out-dir DIR, or --ten-percent"},
    {"render", turf::cli::render_command, "one synthetic frame with its truth: --pose --tilt ... -o NAME.pam"},
    {"corpus", turf::cli::corpus_command, "the deterministic scenario corpus: --seed S -o DIR"},
    {"lines", turf::cli::lines_command, "walls and lines of a frame and their (lambda, zeta): FRAME.pam (--help)"},
    {"robots", turf::cli::robots_command, "other robots of a frame and where they stand: FRAME.pam (--help)"},
    {"lines-experiment", turf::cli::lines_experiment_command,
     "the thesis's wall/line experiments on a corpus: exp1|exp2|table51 --corpus DIR (--help)"},
    {"robots-experiment", turf::cli::robots_experiment_command,
     "the thesis's robot-distance experiment on a corpus: --corpus DIR [--foot pixel|edge] (--help)"},
    {"localize", turf::cli::localize_command,
     "Sensor Resetting Localization over a log of steps, a JSON line each: LOG.jsonl [--seed S] (--help)"},
    {"simulate", turf::cli::simulate_command,
     "the thesis's task experiments in closed loop: return|avoid-lines|avoid-robots [--observe model|frames] (--help)"},
};

int usage(std::FILE* out) {
  std::fprintf(out, "usage: turf COMMAND [ARGS]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr);
  if (std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0) return usage(stdout);
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "turf: unknown command '%s'\n", argv[1]);
  return usage(stderr);
}
