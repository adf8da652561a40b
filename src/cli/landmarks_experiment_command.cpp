// turf landmarks-experiment --corpus DIR: the landmark accuracy experiment on
// a rendered corpus (eval/landmarks_experiment.hpp; docs/accuracy.md).
#include "cli/experiment_output.hpp"
#include "eval/landmarks_experiment.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kFooter =
    "Every frame goes through extract_landmarks with the side file's camera state\n"
    "(the robot's reading). The truth: each pillar of kLandmarks from truth.pose\n"
    "(its distance from the robot's origin, its bearing counter-clockwise from\n"
    "forward); in the image: truth.landmarks lists it; in view: both its bands\n"
    "(radius 50 mm, 200..400 mm) wholly inside the image, [-0.5, 87.5] x [-0.5, 59.5],\n"
    "through the synthetic camera at truth.camera. Each usable reading is matched\n"
    "to a pillar in view within 10 deg of bearing (those naming it first, then any,\n"
    "nearest first); found: a pillar in view with a reading matched; right identity:\n"
    "the reading names it; within 10%: |distance - truth| <= 0.1 truth. Not in view:\n"
    "a usable reading matched to no pillar in view; false: naming a pillar not in\n"
    "the image or more than 10 deg off it. The found sightings are measured again\n"
    "by the reference's four distance rules (height, boundary, width, centres),\n"
    "with each rule's mean signed error. Bands by\n"
    "the true distance: 0-400, 400-800, 800-1200, 1200-1800, 1800-2500, 2500+ mm.\n"
    "The goals (issue), at 400-1800 mm: right identity >= 99% of the found,\n"
    "bearing error median <= 1 deg and p95 <= 3 deg, within 10% in >= 90% of the\n"
    "pillars in view; readings not in view <= 1% of the usable ones; frames with no\n"
    "pillar in the image report none.";

}  // namespace

void add_landmarks_experiment_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<eval::LandmarksExperimentOptions>();
  app->description(wrap(
      "turf landmarks-experiment: the landmark step's accuracy on a rendered corpus: which pillar, its bearing and "
      "its distance against the truth, by distance band, over every frame; and the reference's four distance "
      "rules on the same sightings (docs/accuracy.md, \"Landmarks\")."));
  app->add_option("--corpus", o->corpus, "a corpus from `turf corpus` (DIR/index.json)")->type_name("DIR")->required();
  add_corpus_experiment(app, exit_status, o,
                        CorpusExperiment<eval::LandmarksExperimentOptions, eval::LandmarksExperiment>{
                            eval::run_landmarks_experiment, eval::landmarks_experiment_json,
                            eval::landmarks_experiment_markdown, eval::landmarks_experiment_csv,
                            eval::landmarks_observations_csv, "the summary as CSV, one row per distance band",
                            "every sighting and every pillar in view as CSV (the truth, the reading, its errors, "
                            "the reference's rules)",
                            kFooter});
}

}  // namespace cli
}  // namespace turf
