// turf lines-experiment exp1|exp2|table51 --corpus DIR: the thesis's wall/line
// experiments on a rendered corpus (eval/lines_experiment.hpp; docs/accuracy.md).
#include "cli/experiment_output.hpp"
#include "eval/lines_experiment.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kFooter =
    "Every frame goes through extract_lines with the side file's camera state (the\n"
    "robot's reading). Kept: segments with reliability >= 10 and a usable\n"
    "observation. Each is matched to the truth edge in view (segment_px not null;\n"
    "painted lines: near or far edge, walls: base) minimising\n"
    "|dlambda| / 50 mm + |dzeta| / 10 deg (dzeta wrapped to (-180, 180]); accepted\n"
    "when that is below 3, else unmatched. Which edge of a painted line (they are\n"
    "25 mm apart, within lambda's spread) comes from the image: the one whose true\n"
    "image line passes nearer to the segment's endpoints. A painted line's centre\n"
    "is estimated as lambda + 12.5 mm when field_toward_robot (a near edge),\n"
    "lambda - 12.5 mm otherwise; field_toward_robot is right when it is true for a\n"
    "near edge or a wall's base and false for a far edge. Seen: a view with a\n"
    "segment matched to the line; visible: a view where some edge of it has\n"
    "visible_px >= 10 (the truth's occlusion-aware length).";

std::string experiments_help() {
  std::string out;
  for (const eval::LinesExperimentSpec& s : eval::kLinesExperiments) out += std::string(s.name) + ": " + s.about + "\n";
  return out;
}

}  // namespace

void add_lines_experiment_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<eval::LinesExperimentOptions>();
  app->description(wrap("turf lines-experiment: the thesis's wall/line experiments on a rendered corpus."));
  add_choice(app, "EXPERIMENT", &o->id, eval::kLinesExperimentNames, experiments_help())->required();
  app->add_option("--corpus", o->corpus, "a corpus from `turf corpus` (DIR/index.json)")->type_name("DIR")->required();
  app->add_option_function<std::string>(
         "--rules", [o](const std::string& r) { o->thesis_rules = r == "thesis"; },
         "kDefaultLineParams (default) or kThesisLineParams")
      ->type_name("default|thesis")
      ->check(CLI::IsMember({"default", "thesis"}));
  add_corpus_experiment(app, exit_status, o,
                        CorpusExperiment<eval::LinesExperimentOptions, eval::LinesExperiment>{
                            eval::run_lines_experiment, eval::lines_experiment_json, eval::lines_experiment_markdown,
                            eval::lines_experiment_csv, eval::lines_observations_csv,
                            "the summary as CSV (exp2: one row per distance; table51: per d)",
                            "every kept segment as CSV (frame, match, errors)", kFooter});
}

}  // namespace cli
}  // namespace turf
