// The corpus experiments' outputs (`turf lines-experiment`,
// `turf robots-experiment`): --csv, --observations, --markdown.
#ifndef TURF_CLI_EXPERIMENT_OUTPUT_HPP
#define TURF_CLI_EXPERIMENT_OUTPUT_HPP

#include <memory>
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

// A corpus experiment's command: what it runs and prints, and its help.
template <typename Options, typename Experiment>
struct CorpusExperiment {
  bool (*run)(const Options&, Experiment*, eval::Failure*);
  Json (*json)(const Experiment&);
  std::string (*markdown)(const Experiment&);
  std::string (*csv)(const Experiment&);
  std::string (*observations)(const Experiment&);
  const char* csv_help;
  const char* observations_help;
  const char* footer;
};

// Adds --csv, --observations, --markdown, --actual-camera and the footer to
// `app`, whose action runs the experiment with *options and emits what it
// measured in the asked form.
template <typename Options, typename Experiment>
void add_corpus_experiment(CLI::App* app, int* exit_status, std::shared_ptr<Options> options,
                           const CorpusExperiment<Options, Experiment>& e) {
  auto output = std::make_shared<ExperimentOutputOptions>();
  add_experiment_output_options(app, output.get(), e.csv_help, e.observations_help);
  add_camera_source_flag(app, &options->camera);
  app->footer(e.footer);
  app->callback([options, output, e, exit_status] {
    Experiment result;
    eval::Failure f;
    if (!e.run(*options, &result, &f)) {
      *exit_status = fail(f);
      return;
    }
    *exit_status = emit(*output, {[&] { return e.json(result); }, [&] { return e.markdown(result); },
                                  [&] { return e.csv(result); }, [&] { return e.observations(result); }});
  });
}

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_EXPERIMENT_OUTPUT_HPP
