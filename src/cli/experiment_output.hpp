// The corpus experiments' outputs (`turf lines-experiment`,
// `turf robots-experiment`): --csv, --observations, --markdown.
#ifndef TURF_CLI_EXPERIMENT_OUTPUT_HPP
#define TURF_CLI_EXPERIMENT_OUTPUT_HPP

#include <string>

#include "cli/command.hpp"
#include "eval/frame_input.hpp"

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

// --actual-camera: the side file's truth.camera instead of the robot's reading (a diagnostic).
void add_camera_source_flag(CLI::App* app, eval::CameraSource* source);

// Runs a corpus experiment and emits what it measured in the asked form.
template <typename Options, typename Experiment>
int run_and_emit(const Options& options, const ExperimentOutputOptions& output,
                 bool (*run)(const Options&, Experiment*, eval::Failure*), Json (*json)(const Experiment&),
                 std::string (*markdown)(const Experiment&), std::string (*csv)(const Experiment&),
                 std::string (*observations)(const Experiment&)) {
  Experiment e;
  eval::Failure f;
  if (!run(options, &e, &f)) return fail(f);
  return emit(output, {[&] { return json(e); }, [&] { return markdown(e); }, [&] { return csv(e); },
                       [&] { return observations(e); }});
}

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_EXPERIMENT_OUTPUT_HPP
