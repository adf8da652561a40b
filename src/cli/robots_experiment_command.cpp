// turf robots-experiment --corpus DIR: the thesis's robot-distance experiment
// on a rendered corpus (eval/robots_experiment.hpp; docs/accuracy.md).
#include "cli/experiment_output.hpp"
#include "eval/robots_experiment.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kFooter =
    "Every frame goes through extract_robots with the side file's camera state\n"
    "(the robot's reading). The truth distance is |contact_robot_mm| of the side\n"
    "file's one robot (its footprint's point nearest the point below the\n"
    "observer's lens, in the observer's robot frame). Of the robots found with a\n"
    "usable observation, the one whose (x, y) is nearest that contact point is\n"
    "matched (its distance_mm is the measurement, flagged or not); the others\n"
    "count as other detections. Within 10%: |distance_mm - truth| <= 0.1 truth.\n"
    "The goal (issue): within 10% from 200 to 1000 mm in >= 95% of the views with\n"
    "the contact in the image (contact_px not null); also given: the share among\n"
    "the views where the robot was found at all.";

}  // namespace

void add_robots_experiment_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<eval::RobotsExperimentOptions>();
  app->description(wrap(
      "turf robots-experiment: the thesis's robot-distance experiment (sec. 5.3.2, Fig. 5.8/5.9) on a rendered "
      "corpus. Scenario robot_ahead: the observer at (-800, 0, 0), a robot facing it with its nearest foot "
      "100..1000 mm away (step 100), tilt -35..15 and pan -30..30 in 10 deg steps (42 views per distance)."));
  app->add_option("--corpus", o->corpus, "a corpus from `turf corpus` (DIR/index.json)")->type_name("DIR")->required();
  add_choice(app, "--foot", &o->foot, kFootRuleNames,
             "the found foot's image point (default: kDefaultFootRule): the first dark-green pixel's centre (the "
             "thesis), or where the carpet begins (docs/robots.md)");
  add_corpus_experiment(app, exit_status, o,
                        CorpusExperiment<eval::RobotsExperimentOptions, eval::RobotsExperiment>{
                            eval::run_robots_experiment, eval::robots_experiment_json,
                            eval::robots_experiment_markdown, eval::robots_experiment_csv,
                            eval::robots_observations_csv, "the summary as CSV, one row per distance",
                            "every view as CSV (the truth, the matched robot, its errors)", kFooter});
}

}  // namespace cli
}  // namespace turf
