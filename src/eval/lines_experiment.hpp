// The thesis's wall/line experiments (sec. 5.3.1 exp. 1 and 2, Table 5.1) on
// a rendered corpus: every frame of the scenario through the core's
// extract_lines, exactly as `turf lines` runs it (the camera state from the
// side file, the robot's reading), each kept segment matched to the truth
// (lines_matching.hpp). docs/accuracy.md gives the rule and the results.
#ifndef TURF_EVAL_LINES_EXPERIMENT_HPP
#define TURF_EVAL_LINES_EXPERIMENT_HPP

#include <map>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/frame_input.hpp"
#include "eval/lines_summary.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

enum class LinesExperimentId : std::uint8_t { exp1, exp2, table51 };

struct LinesExperimentSpec {
  LinesExperimentId id;
  const char* name;
  const char* scenario;  // of the corpus
  int line_j;            // the line measured
  const char* group_by;  // the scenario's parameter the rows are by (nullptr: one group)
  const char* about;     // for the usage text
};
extern const LinesExperimentSpec kLinesExperiments[3];
extern const EnumName<LinesExperimentId> kLinesExperimentNames[3];
const LinesExperimentSpec& lines_experiment(LinesExperimentId id);

struct LinesExperimentOptions {
  LinesExperimentId id = LinesExperimentId::exp1;
  std::string corpus;
  bool thesis_rules = false;  // kThesisLineParams instead of kDefaultLineParams
  CameraSource camera = CameraSource::reading;
};

struct LinesExperiment {
  LinesExperimentOptions options;
  bool clean = false;  // the clean corpus
  std::vector<LinesView> views;
  std::map<double, LinesSummary> groups;  // by the spec's parameter (-1 where it is null; 0: one group)
  LinesSummary all;
};

// Runs every frame of the scenario. Failures: the corpus's (cannot_read,
// bad_index), no_frames, a frame's (load_frame), bad_side_file, or the
// wall/line step's status.
bool run_lines_experiment(const LinesExperimentOptions& options, LinesExperiment* out, Failure* f);

// The outputs: the JSON summary, the markdown tables, the CSV summary, and
// every kept segment as CSV.
Json lines_experiment_json(const LinesExperiment& e);
std::string lines_experiment_markdown(const LinesExperiment& e);
std::string lines_experiment_csv(const LinesExperiment& e);
std::string lines_observations_csv(const LinesExperiment& e);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LINES_EXPERIMENT_HPP
