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

enum class LinesExperimentId : std::uint8_t { exp1, exp2, table51, kinds };

struct LinesExperimentSpec {
  LinesExperimentId id;
  const char* name;
  const char* scenario;  // of the corpus
  int line_j;            // the line measured
  const char* group_by;  // the scenario's parameter the rows are by (nullptr: one group)
  const char* about;     // for the usage text
  int min_reliability;   // segments kept: a usable observation and this reliability
};
extern const LinesExperimentSpec kLinesExperiments[4];
extern const EnumName<LinesExperimentId> kLinesExperimentNames[4];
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

// The kinds experiment (every frame): usable segments matched to a wall or a
// painted line, by the truth's distance, with the kind the step said.
struct KindTally {
  int right = 0, wrong = 0, unknown = 0;
  int total() const { return right + wrong + unknown; }
};
constexpr double kKindBandMm = 250, kKindRangeMm = 1500;  // the goal's range: Exp. 2's
struct KindRow {
  KindTally wall, line, all;
};
struct KindsSummary {
  std::map<int, KindRow> by_band;  // lower bound of the truth distance band, mm; kKindRangeMm: beyond the range
  KindRow within;                  // every band up to kKindRangeMm
  int unmatched[3] = {0, 0, 0};    // segments matching nothing, by the kind said (wall, line, unknown)
};
KindsSummary summarize_kinds(const LinesExperiment& e);

// The outputs: the JSON summary, the markdown tables, the CSV summary, and
// every kept segment as CSV.
Json lines_experiment_json(const LinesExperiment& e);
std::string lines_experiment_markdown(const LinesExperiment& e);
std::string lines_experiment_csv(const LinesExperiment& e);
std::string lines_observations_csv(const LinesExperiment& e);
// The kinds experiment's (lines_kinds_report.cpp).
void kinds_json(const LinesExperiment& e, Json* out);
std::string kinds_markdown(const LinesExperiment& e);
std::string kinds_csv(const LinesExperiment& e);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LINES_EXPERIMENT_HPP
