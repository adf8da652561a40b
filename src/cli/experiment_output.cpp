#include "cli/experiment_output.hpp"

#include <cstdio>

#include "host/files.hpp"

namespace turf {
namespace cli {

void add_experiment_output_options(CLI::App* app, ExperimentOutputOptions* o, const std::string& csv_help,
                                   const std::string& observations_help) {
  app->add_option("--csv", o->csv, csv_help)->type_name("FILE");
  app->add_option("--observations", o->observations, observations_help)->type_name("FILE");
  app->add_flag("--markdown", o->markdown, "the summary as markdown tables instead of JSON");
}

void add_camera_source_flag(CLI::App* app, eval::CameraSource* source) {
  app->add_flag_callback(
      "--actual-camera", [source] { *source = eval::CameraSource::actual; },
      "a diagnostic: the side file's truth.camera (the actual head angles and legs) instead of the robot's reading");
}

int emit(const ExperimentOutputOptions& o, const ExperimentOutputs& out) {
  std::string why;
  if (!o.observations.empty() && !host::write_file(o.observations, out.observations(), &why)) {
    return fail("cannot_write", why);
  }
  if (!o.csv.empty() && !host::write_file(o.csv, out.csv(), &why)) return fail("cannot_write", why);
  if (!o.markdown) return print_json(out.json());
  std::fputs(out.markdown().c_str(), stdout);
  return 0;
}

}  // namespace cli
}  // namespace turf
