// What the simulated robot perceives in one step (host only): either the
// thesis's own simulator's readings (`model`, sec. 5.4.1: from the true pose,
// with the noise of eq. 4.3.12-4.3.13; view.hpp), or a frame rendered at the
// true pose and the actual head and legs and run through the core's wall/line,
// robot and landmark steps (`frames`: the real pipeline, closed; nothing is
// modelled, docs/experiments.md).
#ifndef TURF_SIM_OBSERVE_HPP
#define TURF_SIM_OBSERVE_HPP

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/random.hpp"
#include "sim/render.hpp"
#include "sim/world.hpp"
#include "turf/lines.hpp"
#include "turf/localization.hpp"
#include "turf/names.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace sim {

// model: the thesis's simulator's readings from the true pose with the noise
// of eq. 4.3.12-4.3.13; frames: a frame rendered at the true pose, through
// the core's wall/line and robot steps.
enum class ObserveMode : std::uint8_t { model, frames };
extern const EnumName<ObserveMode> kObserveModeNames[2];  // model, frames
inline const char* observe_name(ObserveMode m) { return name_in(kObserveModeNames, m); }

// A wall/line reading and, for the pictures, where it lies on the floor.
struct SeenLine {
  LineReading reading;
  double lambda_mm, zeta_deg;
  int feature;           // model: the feature read (kFieldLines index); frames: -1
  double ends_robot[4];  // Sigma_robot, mm: frames, the segment's floor endpoints; model, the feature's in-field segment
};

// Another robot: the nearest point of its footprint in Sigma_robot (mm).
struct SeenRobot {
  double x_mm, y_mm;
};

struct Percept {
  std::vector<SeenLine> lines;
  std::vector<SeenRobot> robots;
  std::vector<LandmarkReading> landmarks;
  // frames: the core's calls that returned a status their contract does not
  // allow for the arguments given (the library's promise: none, ever).
  std::vector<std::string> broken;
};

// A fault between the world and the core (sim/faults.hpp), frames mode: the
// frame is rendered where the joints are, the core is given the reading;
// the rendered frame is corrupted before the core sees it.
struct FrameFault {
  const CameraState* actual = nullptr;  // the joints as they are (nullptr: as read)
  std::function<void(Frame*)> corrupt;  // applied to the rendered frame, when set
};

// What a behaviour looks for in this step.
struct Looking {
  bool lines = false;      // walls and painted lines
  bool walls = true;       // model: walls are candidates too (else the painted lines only)
  bool nearest_only = true;  // model: only the nearest visible one (the thesis's one reading a step)
  bool kinds_known = true;   // model: the reading says wall or line (else unknown, sec. 5.4.2)
  bool landmarks = false;
  bool robots = false;
};

// The modelled readings' figures that the thesis does not give (docs/experiments.md).
constexpr double kMinVisibleMm = 100.0;      // a wall/line is read when this much of it is in view
constexpr double kRobotViewRangeMm = 2000.0;  // robots farther than this are not seen
constexpr double kRobotRangeNoise = 0.05;     // sd of a robot's distance, share of the distance
constexpr double kRobotBearingNoiseDeg = 2.0;
constexpr double kLandmarkBandMm = 300.0;     // the height where a landmark's two colours meet

class Observer {
 public:
  // frames: rendered with `settings` (the synthetic camera's default noise),
  // the wall/line step's default rules, the robot step's default foot rule.
  Observer(ObserveMode mode, const RenderSettings& settings);
  ~Observer();

  // One step's perception from the true pose and the camera state as read
  // (the frame is rendered with the encoders' and legs' errors on top).
  // `others` are the other robots on the field; `rng` draws every noise and
  // every frame's seed. False when the camera state (read, or actual) is impossible.
  bool look(const FieldPose& truth, const CameraState& reading, const std::vector<OtherRobot>& others,
            const Looking& looking, Random* rng, Percept* out, const FrameFault& fault = FrameFault{});

  ObserveMode mode() const { return mode_; }
  // The last frame rendered (frames mode), or nullptr.
  const Frame* last_frame() const;

 private:
  struct Core;
  ObserveMode mode_;
  RenderSettings settings_;
  std::unique_ptr<Core> core_;
};

// The modelled readings alone (used by `model`).
void model_lines(const FieldPose& truth, const CameraState& camera, const Looking& looking, Random* rng,
                 std::vector<SeenLine>* out);
void model_landmarks(const FieldPose& truth, const CameraState& camera, const FilterParams& params, Random* rng,
                     std::vector<LandmarkReading>* out);
void model_robots(const FieldPose& truth, const CameraState& camera, const std::vector<OtherRobot>& others, Random* rng,
                  std::vector<SeenRobot>* out);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_OBSERVE_HPP
