// The landmark accuracy experiment on a rendered corpus: every frame through
// the core's extract_landmarks, exactly as `turf landmarks FRAME.pam` runs it
// (the camera state from the side file, the robot's reading), each usable
// sighting matched to the pillars of the truth (truth.pose and kLandmarks),
// and the same sightings measured by the reference's three distance rules.
// docs/accuracy.md ("Landmarks") gives the rules and the results (host only).
#ifndef TURF_EVAL_LANDMARKS_EXPERIMENT_HPP
#define TURF_EVAL_LANDMARKS_EXPERIMENT_HPP

#include <map>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/frame_input.hpp"
#include "eval/frame_reports.hpp"
#include "eval/stats.hpp"
#include "reference/landmarks.hpp"
#include "sim/camera.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

constexpr double kLandmarkPlaceDeg = 10;  // a reading within 10 deg of a pillar's bearing is at its place
constexpr double kLandmarkWithin = 0.10;  // the distance within 10 %
// The distance bands: [from_k, from_k+1) mm, the last open.
constexpr int kLandmarkBands = 6;
constexpr double kLandmarkBandFromMm[kLandmarkBands] = {0, 400, 800, 1200, 1800, 2500};
// The goals (the issue), noisy corpus, pillars in view at 400..1800 mm.
constexpr double kLandmarkGoalFromMm = 400, kLandmarkGoalToMm = 1800;
constexpr double kLandmarkGoalIdentity = 0.99;  // of the pillars found
constexpr double kLandmarkGoalBearingMedianDeg = 1, kLandmarkGoalBearingP95Deg = 3;
constexpr double kLandmarkGoalWithinShare = 0.90;    // of the pillars in view
constexpr double kLandmarkGoalNotInViewShare = 0.01;  // of the usable readings (every distance)

// The reference's distance rules (docs/landmarks.md, "Why the apparent height").
constexpr int kLandmarkRules = 4;
// height, boundary, width, centres
extern const EnumName<ref::LandmarkDistanceRule> kLandmarkRuleNames[kLandmarkRules];

// One pillar (kLandmarks[k]) in one frame, from the truth.
struct PillarTruth {
  double x_mm = 0, y_mm = 0;                // its axis in the robot frame (x right, y forward)
  double distance_mm = 0, bearing_deg = 0;  // from the robot's origin, counter-clockwise from forward
  bool in_image = false;                    // truth.landmarks lists it (its bounding box meets the image)
  bool in_view = false;                     // pillar_in_view at truth.camera
};

// Both colour bands (radius 50 mm, 200..400 mm above the field, at (x_mm,
// y_mm) in the robot frame) wholly inside the image: every point of the
// bands' two end circles (64 a circle) in front of the lens and projected
// into the image's area [-0.5, 87.5] x [-0.5, 59.5] (a band's image is the
// hull of its circles' images). Occlusion is not looked at.
bool pillar_in_view(const sim::Camera& camera, double x_mm, double y_mm);

// One sighting of the core.
struct LandmarkSeen {
  int landmark = -1;                        // the pillar it names (index into kLandmarks)
  Status status = Status::ok;               // ok: usable
  double distance_mm = 0, bearing_deg = 0;  // when usable
  double centre[2] = {0, 0};                // M, where the bands meet (px)
  int pillar = -1;                          // the pillar in view it is matched to, or -1
  bool named_right = false;                 // usable, its pillar in truth.landmarks within kLandmarkPlaceDeg
  double rule_mm[kLandmarkRules] = {kNaN, kNaN, kNaN, kNaN};  // the reference's distance by each rule (NaN: none)
  bool usable() const { return status == Status::ok; }
};

struct LandmarkFrame {
  std::string name;
  PillarTruth pillars[kLandmarkCount];
  Status tilt = Status::ok;
  std::vector<LandmarkSeen> seen;
  bool any_in_image() const;
  // The sighting matched to pillar k, or nullptr.
  const LandmarkSeen* matched(int k) const;
};

// The truth of a frame from its side file: truth.pose, truth.landmarks, and
// (pillar_in_view) truth.camera at its core_resolution with model `kind`.
// Failures: bad_side_file (`what` names the frame).
bool read_landmark_truth(const host::Json& side, CameraKind kind, const std::string& what, LandmarkFrame* out,
                         Failure* f);
// The core's sightings (report_landmarks).
void add_sightings(const LandmarksReport& report, LandmarkFrame* out);
// Usable sightings to pillars in view, each at most once: first those naming
// the pillar, then any other, nearest in bearing first, within
// kLandmarkPlaceDeg; and each usable sighting's named_right.
void match_landmarks(LandmarkFrame* frame);
// The reference's distance of each matched sighting by each rule: its
// sighting of the same pillar nearest the core's M (within 2 px), when usable.
void add_rule_distances(const FrameWithCamera& input, LandmarkFrame* frame);

// The bearing error a - b in (-180, 180] deg.
double bearing_difference_deg(double a, double b);

// The pillars in view of one distance band (or range).
struct LandmarksSummary {
  int in_view = 0, found = 0, right = 0, within = 0;  // found: a sighting matched
  Stat bearing_abs_deg, error, error_abs;             // of the found: |bearing error|, relative distance error
  int rules_compared = 0;                             // found, measured by every rule
  Stat rule_abs[kLandmarkRules];                      // of those: |relative error| by each rule
  Stat rule_error[kLandmarkRules];                    // and the relative error (its mean: the rule's bias)
  // The pillars not found, by why: the status of an unusable sighting naming
  // it, else the image tilt's when not ok, else not_seen.
  std::map<std::string, int> missed;
};
void add_pillar(const LandmarkFrame& frame, int k, LandmarksSummary* s);
Json summary_json(const LandmarksSummary& s);

// The sightings of every frame.
struct LandmarkReadings {
  int frames = 0, tilt_not_ok = 0;
  int sightings = 0, usable = 0;
  int at_pillar_in_view = 0, not_in_view = 0;  // usable: matched to a pillar in view, or not
  int false_readings = 0;                      // usable, not named_right
  int frames_without_pillars = 0, frames_without_pillars_reporting = 0;  // none in truth.landmarks
  std::map<std::string, int> unusable;  // the statuses of the sightings that are not usable
};
void add_frame(const LandmarkFrame& frame, LandmarkReadings* r);
Json readings_json(const LandmarkReadings& r);

struct LandmarksExperimentOptions {
  std::string corpus;
  CameraSource camera = CameraSource::reading;
};

struct LandmarkGoal {
  const char* name;  // JSON key
  std::string goal, measured;
  bool met;
};

struct LandmarksExperiment {
  LandmarksExperimentOptions options;
  bool clean = false;
  std::vector<LandmarkFrame> frames;
  LandmarksSummary bands[kLandmarkBands], goal_range, all;
  LandmarkReadings readings;
  std::vector<LandmarkGoal> goals() const;
};
// The band of a distance.
int landmark_band(double distance_mm);
void summarize(LandmarksExperiment* e);

// Every frame of the corpus. Failures: the corpus's, no_frames, a frame's
// (load_frame), bad_side_file, the landmark step's status.
bool run_landmarks_experiment(const LandmarksExperimentOptions& options, LandmarksExperiment* out, Failure* f);

Json landmarks_experiment_json(const LandmarksExperiment& e);
std::string landmarks_experiment_markdown(const LandmarksExperiment& e);
std::string landmarks_experiment_csv(const LandmarksExperiment& e);
std::string landmarks_observations_csv(const LandmarksExperiment& e);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LANDMARKS_EXPERIMENT_HPP
