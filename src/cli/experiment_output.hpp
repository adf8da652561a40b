// The corpus experiments' outputs (`turf lines-experiment`,
// `turf robots-experiment`): --csv, --observations, --markdown.
#ifndef TURF_CLI_EXPERIMENT_OUTPUT_HPP
#define TURF_CLI_EXPERIMENT_OUTPUT_HPP

#include <string>

#include "cli/command.hpp"

namespace turf {
namespace cli {

struct ExperimentOutputOptions {
  std::string csv, observations;
  bool markdown = false;
};
void add_experiment_output_options(CLI::App* app, ExperimentOutputOptions* o, const std::string& csv_help,
                                   const std::string& observations_help);

// What an experiment produced, each built only when asked for.
struct ExperimentOutputs {
  std::function<Json()> json;
  std::function<std::string()> markdown, csv, observations;
};
// Writes the observations and the CSV (when asked), then prints the markdown
// or the JSON; returns the exit status (cannot_write: 1).
int emit(const ExperimentOutputOptions& o, const ExperimentOutputs& out);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_EXPERIMENT_OUTPUT_HPP
